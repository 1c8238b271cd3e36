#pragma once
// Counts and extents of a map, as `cndt info` and the `cndt map` summary
// report them. Computed by one read-only walk over the leaves.

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>

#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::cli {

struct MapStatistics {
  size_t nodes = 0;             ///< all nodes, inner ones included (OcTree::size)
  size_t leaves = 0;            ///< leaves at any depth
  size_t occupied_leaves = 0;
  size_t free_leaves = 0;
  double occupied_volume_m3 = 0.0;  ///< pruned leaves count with their whole volume
  size_t payload_cells = 0;     ///< cells holding a Gaussian, labels or a cluster
  size_t gaussian_cells = 0;    ///< cells with a valid Gaussian
  /// Occupied leaves per majority semantic class (0 = no label).
  std::map<uint16_t, size_t> occupied_per_class;
  size_t occupied_moving = 0;   ///< occupied leaves of a moving class (252-259)
  size_t clusters = 0;
  size_t largest_cluster = 0;   ///< cells
  size_t clustered_cells = 0;
  size_t memory_bytes = 0;      ///< ClusteredNdtOcTree::memoryUsage
  bool has_leaves = false;
  std::array<double, 3> min{}, max{};  ///< bounds of all leaves (m)
  bool has_occupied = false;
  std::array<double, 3> occupied_min{}, occupied_max{};  ///< bounds of the occupied leaves (m)
};

MapStatistics computeMapStatistics(const ClusteredNdtOcTree& tree);

}  // namespace cndt::cli
