// The occupied cells of a map as points (shared by the PCD and PLY writers).

#include "cndt_octomap/io/CellCloudExport.h"

#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt::io {

std::vector<CellPoint> occupiedCellPoints(const ClusteredNdtOcTree& tree) {
  std::vector<CellPoint> cells;
  if (!tree.getRoot()) return cells;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const ClusteredNdtOcTreeNode& leaf = *it;
    if (!tree.isNodeOccupied(leaf)) continue;
    CellPoint p;
    // A cell with points is where its points are; only cells without any
    // (pruned leaves, OctoMap-mode cells of unlabelled scans) fall back to
    // the leaf centre.
    if (leaf.hasPayload() && leaf.getPointCount() > 0.0f) {
      const Eigen::Vector3d mean = leaf.getMean();
      p.x = static_cast<float>(mean.x());
      p.y = static_cast<float>(mean.y());
      p.z = static_cast<float>(mean.z());
    } else {
      const octomap::point3d c = it.getCoordinate();
      p.x = c.x();
      p.y = c.y();
      p.z = c.z();
    }
    p.label = makeLabel(leaf.getLabel(), leaf.getInstance());
    p.cluster = leaf.getClusterId();
    p.occupancy = static_cast<float>(leaf.getOccupancy());
    cells.push_back(p);
  }
  return cells;
}

}  // namespace cndt::io
