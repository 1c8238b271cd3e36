#include "MapStatistics.h"

#include <algorithm>

#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt::cli {

MapStatistics computeMapStatistics(const ClusteredNdtOcTree& tree) {
  MapStatistics s;
  s.nodes = tree.size();
  s.payload_cells = tree.payloadCellCount();
  s.clusters = tree.clusters().count();
  s.largest_cluster = tree.clusters().largestClusterSize();
  s.memory_bytes = tree.memoryUsage();
  if (!tree.getRoot()) return s;

  auto grow = [](std::array<double, 3>& lo, std::array<double, 3>& hi, bool& any, const octomap::point3d& c,
                 double half) {
    for (int a = 0; a < 3; ++a) {
      const double l = c(a) - half, h = c(a) + half;
      lo[a] = any ? std::min(lo[a], l) : l;
      hi[a] = any ? std::max(hi[a], h) : h;
    }
    any = true;
  };
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const ClusteredNdtOcTreeNode& leaf = *it;
    ++s.leaves;
    const double size = it.getSize();
    const octomap::point3d centre = it.getCoordinate();
    grow(s.min, s.max, s.has_leaves, centre, size / 2.0);
    if (leaf.hasGaussian()) ++s.gaussian_cells;
    if (leaf.getClusterId() != 0) ++s.clustered_cells;
    if (!tree.isNodeOccupied(leaf)) {
      ++s.free_leaves;
      continue;
    }
    ++s.occupied_leaves;
    s.occupied_volume_m3 += size * size * size;
    const uint16_t label = leaf.getLabel();
    ++s.occupied_per_class[label];
    if (isMovingClass(label)) ++s.occupied_moving;
    grow(s.occupied_min, s.occupied_max, s.has_occupied, centre, size / 2.0);
  }
  return s;
}

}  // namespace cndt::cli
