#include "cndt_octomap/eval/Scoring.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "cndt_octomap/SemanticKittiLabels.h"
#include "cndt_octomap/eval/RadiusSearch.h"

namespace cndt::eval {
namespace {

void checkKept(const GroundTruthCloud& gt, const std::vector<uint8_t>& kept, const char* who) {
  gt.check();
  if (kept.size() != gt.size())
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(gt.size()) + " ground-truth points but " +
                                std::to_string(kept.size()) + " decisions");
}

}  // namespace

void GroundTruthCloud::check() const {
  if (dynamic.size() != points.size() || (!labels.empty() && labels.size() != points.size()))
    throw std::invalid_argument("GroundTruthCloud: " + std::to_string(points.size()) + " points but " +
                                std::to_string(dynamic.size()) + " dynamic flags and " +
                                std::to_string(labels.size()) + " labels");
}

std::vector<size_t> addGroundTruth(GroundTruthCloud& gt, const octomap::Pointcloud& points,
                                   const std::vector<uint32_t>& labels, const octomap::point3d& origin,
                                   const std::vector<uint8_t>& mask, const GroundTruthRule& rule) {
  if (labels.size() != points.size())
    throw std::invalid_argument("addGroundTruth: " + std::to_string(points.size()) + " points but " +
                                std::to_string(labels.size()) + " labels");
  if (!mask.empty() && mask.size() != points.size())
    throw std::invalid_argument("addGroundTruth: " + std::to_string(points.size()) + " points but a mask of " +
                                std::to_string(mask.size()));
  const bool keep_labels = gt.size() == 0 || !gt.labels.empty();
  const double min_r2 = rule.min_range_m > 0.0 ? rule.min_range_m * rule.min_range_m : -1.0;
  const double max_r2 = rule.max_range_m > 0.0 ? rule.max_range_m * rule.max_range_m : -1.0;
  std::vector<size_t> taken;
  for (size_t i = 0; i < points.size(); ++i) {
    if (!mask.empty() && mask[i] != 1) continue;
    const uint16_t cls = labelClass(labels[i]);
    if (std::find(rule.ignored_classes.begin(), rule.ignored_classes.end(), cls) != rule.ignored_classes.end())
      continue;
    const octomap::point3d& p = points[i];
    const double dx = static_cast<double>(p.x()) - origin.x(), dy = static_cast<double>(p.y()) - origin.y(),
                 dz = static_cast<double>(p.z()) - origin.z();
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (r2 < min_r2 || (max_r2 >= 0.0 && r2 > max_r2)) continue;
    gt.points.push_back(p);
    gt.dynamic.push_back(isMovingClass(cls) ? 1 : 0);
    if (keep_labels) gt.labels.push_back(labels[i]);
    taken.push_back(i);
  }
  return taken;
}

AccuracyCounts countAccuracy(const GroundTruthCloud& gt, const std::vector<uint8_t>& kept) {
  checkKept(gt, kept, "countAccuracy");
  AccuracyCounts c;
  for (size_t i = 0; i < kept.size(); ++i) {
    if (gt.dynamic[i]) {
      ++c.dynamic_points;
      c.dynamic_removed += kept[i] == 0;
    } else {
      ++c.static_points;
      c.static_kept += kept[i] != 0;
    }
  }
  return c;
}

std::vector<uint8_t> keptByNearbyOutput(const RadiusSearch& output, const GroundTruthCloud& gt, unsigned threads) {
  return output.anyWithin(gt.points, threads);
}

std::vector<uint8_t> keptByNearbyOutput(const RadiusSearch& output, const GroundTruthCloud& gt,
                                        const std::vector<uint8_t>& in_output, unsigned threads) {
  checkKept(gt, in_output, "keptByNearbyOutput");
  octomap::Pointcloud rest;
  std::vector<size_t> where;
  for (size_t i = 0; i < in_output.size(); ++i)
    if (!in_output[i]) {
      rest.push_back(gt.points[i]);
      where.push_back(i);
    }
  std::vector<uint8_t> kept(in_output.size(), 0);
  for (size_t i = 0; i < in_output.size(); ++i) kept[i] = in_output[i] ? 1 : 0;
  const std::vector<uint8_t> found = output.anyWithin(rest, threads);
  for (size_t k = 0; k < where.size(); ++k) kept[where[k]] = found[k];
  return kept;
}

std::vector<ObjectRemoval> objectRemoval(const GroundTruthCloud& gt, const std::vector<uint8_t>& kept) {
  checkKept(gt, kept, "objectRemoval");
  if (gt.labels.empty()) return {};
  // Keyed by instance first so that one object's classes sort together.
  std::map<std::pair<uint16_t, uint16_t>, ObjectRemoval> objects;
  for (size_t i = 0; i < kept.size(); ++i) {
    if (!gt.dynamic[i]) continue;
    const uint32_t label = gt.labels[i];
    ObjectRemoval& o = objects[{labelInstance(label), labelClass(label)}];
    o.label = label;
    ++o.points;
    o.removed += kept[i] == 0;
  }
  std::vector<ObjectRemoval> out;
  out.reserve(objects.size());
  for (const auto& [key, o] : objects) out.push_back(o);
  return out;
}

size_t residualDynamicCells(const ClusteredNdtOcTree& map, const GroundTruthCloud& gt) {
  gt.check();
  struct Held {
    bool dynamic = false, static_ = false;
  };
  // Keyed by the leaf, so that a pruned leaf counts once (as in the density).
  std::unordered_map<const ClusteredNdtOcTreeNode*, Held> cells;
  for (size_t i = 0; i < gt.size(); ++i) {
    const ClusteredNdtOcTreeNode* node = map.search(gt.points[i]);
    if (!node || !map.isNodeOccupied(node)) continue;
    Held& h = cells[node];
    (gt.dynamic[i] ? h.dynamic : h.static_) = true;
  }
  size_t n = 0;
  for (const auto& [leaf, h] : cells) n += h.dynamic && !h.static_;
  return n;
}

}  // namespace cndt::eval
