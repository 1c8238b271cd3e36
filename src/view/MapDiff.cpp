#include "cndt_octomap/view/MapDiff.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

namespace cndt::view {
namespace {

// One integer per (first key, depth): 3 x 16 bits of key, 5 of depth.
uint64_t leafId(const CellTable& t, size_t i) {
  return static_cast<uint64_t>(t.key[3 * i]) | static_cast<uint64_t>(t.key[3 * i + 1]) << 16 |
         static_cast<uint64_t>(t.key[3 * i + 2]) << 32 | static_cast<uint64_t>(t.depth[i]) << 48;
}

std::unordered_map<uint64_t, uint32_t> indexOf(const CellTable& t) {
  std::unordered_map<uint64_t, uint32_t> index;
  index.reserve(t.size());
  for (size_t i = 0; i < t.size(); ++i) index.emplace(leafId(t, i), static_cast<uint32_t>(i));
  return index;
}

// Whether `tree` holds the leaf i of `t` as occupied: the node it has at the
// leaf's key, down to the leaf's depth (a coarser pruned leaf covers it; an
// inner node is occupied when a leaf below it is, as OctoMap keeps inner
// log-odds at the maximum of the children).
bool occupiedIn(const ClusteredNdtOcTree& tree, const CellTable& t, size_t i) {
  const unsigned depth = t.depth[i];
  // OctoMap's key of a node at `depth` is the finest key just above its centre.
  const uint16_t half = depth < 16 ? static_cast<uint16_t>(1u << (15u - depth)) : 0;
  const octomap::OcTreeKey key(static_cast<uint16_t>(t.key[3 * i] + half), static_cast<uint16_t>(t.key[3 * i + 1] + half),
                               static_cast<uint16_t>(t.key[3 * i + 2] + half));
  const ClusteredNdtOcTreeNode* node = tree.search(key, depth);
  return node && tree.isNodeOccupied(node);
}

using ObjectId = std::tuple<RemovedObject::Kind, uint16_t, uint16_t, uint32_t>;

ObjectId objectOf(const CellTable& t, size_t i) {
  if (t.instance[i] != 0) return {RemovedObject::Kind::Instance, t.label[i], t.instance[i], 0};
  if (t.cluster[i] != 0) return {RemovedObject::Kind::Cluster, t.label[i], 0, t.cluster[i]};
  return {RemovedObject::Kind::Class, t.label[i], 0, 0};
}

}  // namespace

CellTableDiff diffCellTables(const ClusteredNdtOcTree& first_tree, const CellTable& first,
                             const ClusteredNdtOcTree& second_tree, const CellTable& second) {
  if (std::abs(first_tree.getResolution() - second_tree.getResolution()) > 1e-9)
    throw std::invalid_argument("the maps have different resolutions (" + std::to_string(first_tree.getResolution()) +
                                " and " + std::to_string(second_tree.getResolution()) +
                                " m): they cannot be compared cell by cell");
  CellTableDiff d;
  const auto second_index = indexOf(second);
  d.first.resize(first.size());
  d.first_match.assign(first.size(), CellTableDiff::kNoMatch);
  d.second_match.assign(second.size(), CellTableDiff::kNoMatch);
  for (size_t i = 0; i < first.size(); ++i) {
    if (auto it = second_index.find(leafId(first, i)); it != second_index.end()) {
      d.first_match[i] = it->second;
      d.second_match[it->second] = static_cast<uint32_t>(i);
    }
    const bool kept = d.first_match[i] != CellTableDiff::kNoMatch || occupiedIn(second_tree, first, i);
    d.first[i] = kept ? CellChange::Kept : CellChange::Removed;
    ++(kept ? d.summary.kept : d.summary.removed);
  }
  d.second.resize(second.size());
  for (size_t i = 0; i < second.size(); ++i) {
    const bool kept = d.second_match[i] != CellTableDiff::kNoMatch || occupiedIn(first_tree, second, i);
    d.second[i] = kept ? CellChange::Kept : CellChange::Added;
    d.summary.added += !kept;
  }

  // Objects: every cell of the first map counts towards its object's size,
  // the removed ones towards what it lost.
  std::map<ObjectId, RemovedObject> objects;
  const double res = first_tree.getResolution();
  for (size_t i = 0; i < first.size(); ++i) {
    const ObjectId id = objectOf(first, i);
    RemovedObject& o = objects[id];
    o.kind = std::get<0>(id);
    o.label = std::get<1>(id);
    o.instance = std::get<2>(id);
    o.cluster = std::get<3>(id);
    ++o.cells;
    if (d.first[i] != CellChange::Removed) continue;
    ++o.removed;
    for (int a = 0; a < 3; ++a) o.centre[a] += leafCentre(first.key[3 * i + a], first.depth[i], res);
  }
  for (auto& [id, o] : objects) {
    if (o.removed == 0) continue;
    o.centre /= static_cast<double>(o.removed);
    d.summary.removed_objects.push_back(o);
  }
  std::stable_sort(d.summary.removed_objects.begin(), d.summary.removed_objects.end(),
                   [](const RemovedObject& a, const RemovedObject& b) {
                     const bool a_object = a.kind != RemovedObject::Kind::Class;
                     const bool b_object = b.kind != RemovedObject::Kind::Class;
                     if (a_object != b_object) return a_object;
                     return a.removed > b.removed;
                   });
  return d;
}

MapDiff diffMaps(const ClusteredNdtOcTree& first, const ClusteredNdtOcTree& second) {
  return diffCellTables(first, occupiedCells(first), second, occupiedCells(second)).summary;
}

}  // namespace cndt::view
