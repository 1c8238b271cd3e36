#include "cndt_octomap/eval/DynamicDensity.h"

#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt::eval {

DensityResult dynamicCellDensity(const ClusteredNdtOcTree& map, size_t scans) {
  DensityResult r;
  r.scans = scans;
  for (auto it = map.begin_leafs(), end = map.end_leafs(); it != end; ++it) {
    if (!map.isNodeOccupied(*it)) continue;
    ++r.occupied_cells;
    if (it->hasPayload() && isMovingClass(it->getLabel())) ++r.dynamic_cells;
  }
  return r;
}

}  // namespace cndt::eval
