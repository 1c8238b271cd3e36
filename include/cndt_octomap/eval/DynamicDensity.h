#pragma once
// Dynamic-cell density, the paper's Tables I and II: occupied cells whose
// majority label is one of SemanticKITTI's moving classes (252-259), divided
// by the number of scans that built the map. A moving object leaves a trail
// of such cells wherever the map has not yet cleared it, so the density says
// how much of the traffic a mode keeps.

#include <cstddef>

#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::eval {

struct DensityResult {
  size_t occupied_cells = 0;  ///< occupied leaves (a pruned leaf counts once)
  size_t dynamic_cells = 0;   ///< occupied leaves whose majority class is a moving class
  size_t scans = 0;           ///< scans the density is taken over
  /// dynamic_cells / scans (cells per scan); 0 for 0 scans.
  double density() const { return scans ? static_cast<double>(dynamic_cells) / static_cast<double>(scans) : 0.0; }
};

/// Counts the map's dynamic cells. `scans` is the number of scans the map
/// was built from (usually map.scanCount(); a map continued from another
/// counts those too). Ghosts (vacated cluster members below log-odds 0) are
/// free and do not count. Labels live only on cells with a payload, so
/// pruned leaves never count as dynamic.
DensityResult dynamicCellDensity(const ClusteredNdtOcTree& map, size_t scans);

}  // namespace cndt::eval
