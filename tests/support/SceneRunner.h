#pragma once
// Drives maps through test scenes: a sensor moving along lanes past parked
// boxes, several maps (modes) fed the same scans, and counts of an object's
// cells per scan.

#include <functional>
#include <set>
#include <vector>

#include "SyntheticScene.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::test {

using KeySet = std::set<std::tuple<int, int, int>>;

inline std::tuple<int, int, int> keyTuple(const octomap::OcTreeKey& k) { return {k[0], k[1], k[2]}; }
inline octomap::OcTreeKey tupleKey(const std::tuple<int, int, int>& t) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(std::get<0>(t)),
                            static_cast<octomap::key_type>(std::get<1>(t)),
                            static_cast<octomap::key_type>(std::get<2>(t)));
}

/// Sensor positions along a lane at height 1.7 m, from x0 to x1 in steps.
inline std::vector<Eigen::Vector3d> lane(double x0, double x1, double y, double step) {
  std::vector<Eigen::Vector3d> out;
  const int n = static_cast<int>(std::floor(std::abs(x1 - x0) / step + 1e-9));
  for (int i = 0; i <= n; ++i) out.emplace_back(x0 + (x1 > x0 ? 1 : -1) * i * step, y, 1.7);
  return out;
}

inline ClusteredNdtOcTree makeMap(UpdateMode mode, double res,
                                  const std::function<void(ClusteringSettings&)>& tweak = {}) {
  ClusteredNdtOcTree tree(res);
  tree.setUpdateMode(mode);
  NdtSensorModel model;
  model.min_range_m = 0.5;
  tree.setSensorModel(model);
  ClusteringSettings settings;
  if (tweak) tweak(settings);
  tree.setClusteringSettings(settings);
  return tree;
}

inline void drive(const Scene& scene, const std::vector<Eigen::Vector3d>& poses,
                  std::vector<ClusteredNdtOcTree*> maps, const LidarPattern& lidar,
                  const std::function<void(size_t)>& after_scan = {}) {
  for (size_t i = 0; i < poses.size(); ++i) {
    const Scan scan = castScan(scene, poses[i], lidar);
    for (ClusteredNdtOcTree* m : maps) m->insertPointCloud(scan.points, scan.labels, scan.origin);
    if (after_scan) after_scan(i);
  }
}

/// Occupied cells whose majority label is `label` (class and instance).
inline KeySet occupiedCellsOf(const ClusteredNdtOcTree& tree, uint32_t label) {
  KeySet out;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it)
    if (tree.isNodeOccupied(*it) && it->hasPayload() && it->getLabel() == labelClass(label) &&
        it->getInstance() == labelInstance(label))
      out.insert(keyTuple(it.getKey()));
  return out;
}

/// Occupied cells of `label` that hold at least `min_points` points.
inline KeySet observedCellsOf(const ClusteredNdtOcTree& tree, uint32_t label, float min_points) {
  KeySet out;
  for (const auto& t : occupiedCellsOf(tree, label))
    if (tree.search(tupleKey(t))->getPointCount() >= min_points) out.insert(t);
  return out;
}

/// How many of `cells` are occupied in `tree` now.
inline size_t stillOccupied(const ClusteredNdtOcTree& tree, const KeySet& cells) {
  size_t n = 0;
  for (const auto& t : cells) {
    const auto* node = tree.search(tupleKey(t));
    n += node && tree.isNodeOccupied(node);
  }
  return n;
}

}  // namespace cndt::test
