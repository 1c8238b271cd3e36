#include "cndt_octomap/eval/Lifelong.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cndt::eval {
namespace {

const sim::BoxRecord* boxOf(const sim::GroundTruth& truth, uint16_t instance, bool former) {
  for (const sim::BoxRecord& b : truth.boxes)
    if (b.instance == instance && (former ? b.scan == -1 : b.scan >= 0)) return &b;
  return nullptr;
}

// Keys of the cells whose centre lies within the box grown by margin_m.
std::vector<octomap::OcTreeKey> cellsInBox(const ClusteredNdtOcTree& map, const sim::BoxRecord& box,
                                           double margin_m) {
  const double c = std::cos(box.yaw), s = std::sin(box.yaw);
  const double hl = 0.5 * box.length + margin_m, hw = 0.5 * box.width + margin_m,
               hh = 0.5 * box.height + margin_m;
  const double ex = std::abs(c) * hl + std::abs(s) * hw, ey = std::abs(s) * hl + std::abs(c) * hw;
  octomap::OcTreeKey lo, hi;
  const Eigen::Vector3d& m = box.centre;
  if (!map.coordToKeyChecked(octomap::point3d(static_cast<float>(m.x() - ex), static_cast<float>(m.y() - ey),
                                              static_cast<float>(m.z() - hh)),
                             lo) ||
      !map.coordToKeyChecked(octomap::point3d(static_cast<float>(m.x() + ex), static_cast<float>(m.y() + ey),
                                              static_cast<float>(m.z() + hh)),
                             hi))
    return {};
  std::vector<octomap::OcTreeKey> out;
  octomap::OcTreeKey k;
  for (unsigned x = lo[0]; x <= hi[0]; ++x)
    for (unsigned y = lo[1]; y <= hi[1]; ++y)
      for (unsigned z = lo[2]; z <= hi[2]; ++z) {
        k[0] = static_cast<octomap::key_type>(x);
        k[1] = static_cast<octomap::key_type>(y);
        k[2] = static_cast<octomap::key_type>(z);
        const octomap::point3d p = map.keyToCoord(k);
        if (box.contains(Eigen::Vector3d(p.x(), p.y(), p.z()), margin_m)) out.push_back(k);
      }
  return out;
}

// An occupied cell whose majority label is the object's class and instance
// (or the class without any instance id).
bool carriesObject(const ClusteredNdtOcTree& map, const octomap::OcTreeKey& key, uint16_t class_id,
                   uint16_t instance) {
  const ClusteredNdtOcTreeNode* node = map.search(key);
  if (!node || !node->hasPayload() || !map.isNodeOccupied(node)) return false;
  if (node->getLabel() != class_id) return false;
  const uint16_t cell_instance = node->getInstance();
  return cell_instance == instance || cell_instance == 0;
}

bool occupied(const ClusteredNdtOcTree& map, const octomap::OcTreeKey& key) {
  const ClusteredNdtOcTreeNode* node = map.search(key);
  return node && map.isNodeOccupied(node);
}

// Whether the segment a -> a + d (t in [0, 1]) meets the box (slab test).
bool segmentMeetsBox(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& a, const Eigen::Vector3d& d) {
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (a[i] < box.min()[i] || a[i] > box.max()[i]) return false;
      continue;
    }
    double ta = (box.min()[i] - a[i]) / d[i], tb = (box.max()[i] - a[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

long DepartedObject::scansToRemove() const {
  if (initial_cells == 0) return 0;
  if (removed_scan < 0) return -1;
  if (first_seen_scan < 0 || removed_scan < first_seen_scan) return 0;
  return removed_scan - first_seen_scan + 1;
}

LifelongEvaluation::LifelongEvaluation(const ClusteredNdtOcTree& before, const sim::GroundTruth& after,
                                       const LifelongSettings& settings)
    : settings_(settings) {
  if (!(settings.damaged_fraction > 0.0 && settings.damaged_fraction <= 1.0))
    throw std::invalid_argument("LifelongSettings: damaged_fraction must be in (0, 1]");
  if (settings.min_rays_seen == 0) throw std::invalid_argument("LifelongSettings: min_rays_seen must be >= 1");
  margin_m_ = settings.box_margin_m >= 0.0 ? settings.box_margin_m : 0.5 * std::sqrt(3.0) * before.getResolution();
  for (const sim::ObjectRecord& o : after.objects) {
    if (o.status == sim::ObjectStatus::Left) {
      const sim::BoxRecord* box = boxOf(after, o.instance, true);
      if (!box) continue;
      Tracked t{*box, {}, {}, {}};
      for (const auto& k : cellsInBox(before, *box, margin_m_))
        if (carriesObject(before, k, o.class_id, o.instance)) t.cells.push_back(k);
      const double half = 0.5 * before.getResolution();
      for (const auto& k : t.cells) {
        const octomap::point3d c = before.keyToCoord(k);
        const Eigen::Vector3d centre(c.x(), c.y(), c.z());
        t.cubes.emplace_back(centre.array() - half, centre.array() + half);
        t.bounds.extend(t.cubes.back());
      }
      DepartedObject d;
      d.instance = o.instance;
      d.class_id = o.class_id;
      d.class_name = o.class_name;
      d.initial_cells = t.cells.size();
      departed_.push_back(d);
      departed_cells_.push_back(std::move(t));
    } else if (o.status == sim::ObjectStatus::Static) {
      const sim::BoxRecord* box = boxOf(after, o.instance, false);
      if (!box) continue;
      Tracked t{*box, {}, {}, {}};
      for (const auto& k : cellsInBox(before, *box, margin_m_))
        if (carriesObject(before, k, o.class_id, o.instance)) t.cells.push_back(k);
      StayingObject st;
      st.instance = o.instance;
      st.class_id = o.class_id;
      st.class_name = o.class_name;
      st.initial_cells = t.cells.size();
      staying_.push_back(st);
      staying_cells_.push_back(std::move(t));
    } else if (o.status == sim::ObjectStatus::Arrived) {
      const sim::BoxRecord* box = boxOf(after, o.instance, false);
      if (!box) continue;
      Tracked t{*box, cellsInBox(before, *box, margin_m_), {}, {}};
      ArrivedObject a;
      a.instance = o.instance;
      a.class_id = o.class_id;
      a.class_name = o.class_name;
      arrived_.push_back(a);
      arrived_cells_.push_back(std::move(t));
    }
  }
}

void LifelongEvaluation::addScan(const ClusteredNdtOcTree& map, const octomap::Pointcloud& points,
                                 const octomap::point3d& origin) {
  LifelongScan rec;
  rec.scan = scans_.size();
  const long scan = static_cast<long>(rec.scan);
  const Eigen::Vector3d o(origin.x(), origin.y(), origin.z());
  for (size_t i = 0; i < departed_.size(); ++i) {
    DepartedObject& d = departed_[i];
    const Tracked& t = departed_cells_[i];
    uint32_t rays = 0;
    if (!t.cubes.empty()) {
      for (size_t p = 0; p < points.size(); ++p) {
        const Eigen::Vector3d dir = Eigen::Vector3d(points[p].x(), points[p].y(), points[p].z()) - o;
        if (!segmentMeetsBox(t.bounds, o, dir)) continue;
        for (const auto& cube : t.cubes)
          if (segmentMeetsBox(cube, o, dir)) {
            ++rays;
            break;
          }
      }
    }
    d.rays.push_back(rays);
    if (d.first_seen_scan < 0 && rays >= settings_.min_rays_seen) d.first_seen_scan = scan;
    uint32_t residual = 0;
    for (const auto& k : t.cells) residual += carriesObject(map, k, d.class_id, d.instance);
    d.residual.push_back(residual);
    if (residual > 0)
      d.removed_scan = -1;
    else if (d.removed_scan < 0 && d.initial_cells > 0)
      d.removed_scan = scan;
    const size_t until = d.removed_scan >= 0 ? static_cast<size_t>(d.removed_scan) : d.rays.size() - 1;
    d.seen_scans = 0;
    for (size_t k = 0; k <= until; ++k) d.seen_scans += d.rays[k] >= settings_.min_rays_seen;
    rec.residual_cells += residual;
    rec.departed_seen += d.first_seen_scan >= 0;
  }
  for (size_t i = 0; i < staying_.size(); ++i) {
    StayingObject& st = staying_[i];
    size_t removed = 0;
    for (const auto& k : staying_cells_[i].cells) removed += !occupied(map, k);
    st.removed_cells = removed;
    st.max_removed_cells = std::max(st.max_removed_cells, removed);
    rec.false_removed_cells += removed;
  }
  for (size_t i = 0; i < arrived_.size(); ++i) {
    ArrivedObject& a = arrived_[i];
    size_t cells = 0;
    for (const auto& k : arrived_cells_[i].cells) cells += carriesObject(map, k, a.class_id, a.instance);
    a.cells = cells;
    if (cells > 0 && a.first_mapped_scan < 0) a.first_mapped_scan = scan;
    rec.arrived_cells += cells;
  }
  scans_.push_back(rec);
}

size_t LifelongEvaluation::damagedStayingObjects() const {
  size_t n = 0;
  for (const StayingObject& st : staying_)
    if (st.initial_cells > 0 &&
        static_cast<double>(st.removed_cells) >= settings_.damaged_fraction * static_cast<double>(st.initial_cells))
      ++n;
  return n;
}

}  // namespace cndt::eval
