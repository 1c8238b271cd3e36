#pragma once
// The leaves of a map as columns (one array per field), the form in which
// `cndt view` ships them to the browser and picks them back out of a click.
//
// Leaves are listed in the tree's depth-first order, children 0 to 7 (x is
// bit 0 of the child index, y bit 1, z bit 2), which is Morton order of the
// keys: the leaves under any inner node are one contiguous run, so a page can
// cut the map into spatial chunks without sorting. A leaf is named by its
// first finest key (the corner of its cube with the smallest key) and its
// depth: it covers 2^(16 - depth) finest cells along each axis.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::view {

/// Flags of a cell (CellTable::flags).
enum CellFlag : uint8_t {
  kCellHasPayload = 1,   ///< the cell holds an NdtCell (Gaussian, labels, cluster, counts)
  kCellHasGaussian = 2,  ///< its Gaussian has enough points for the ray model
};

/// Occupied leaves with their occupancy and payload.
struct CellTable {
  std::vector<uint16_t> key;    ///< 3 per cell: first finest key x y z
  std::vector<uint8_t> depth;   ///< tree depth of the leaf (16: a finest cell)
  std::vector<float> log_odds;  ///< the node's log-odds occupancy
  std::vector<uint8_t> flags;   ///< CellFlag bits
  std::vector<uint16_t> label;     ///< majority class (0: none)
  std::vector<uint16_t> instance;  ///< heaviest instance of the majority class (0: none)
  std::vector<uint32_t> cluster;   ///< cluster id (0: none)
  std::vector<float> membership;   ///< membership delta in [0, 1]
  std::vector<float> points;       ///< N, points merged into the Gaussian (capped)
  std::vector<float> mean;         ///< 3 per cell, world frame (m)
  std::vector<float> covariance;   ///< 6 per cell: sample covariance xx xy xz yy yz zz (m^2)
  std::vector<float> hits;         ///< o: recent scans that hit the cell (decayed)
  std::vector<float> passes;       ///< e: recent scans that passed through its Gaussian (decayed)
  /// The label histogram: hist_count[i] entries per cell, stored one cell
  /// after the other in hist_label (class | instance << 16) and hist_weight.
  std::vector<uint8_t> hist_count;
  std::vector<uint32_t> hist_label;
  std::vector<float> hist_weight;

  size_t size() const { return depth.size(); }
};

/// Free leaves: where they are and how free.
struct FreeCellTable {
  std::vector<uint16_t> key;  ///< 3 per cell: first finest key
  std::vector<uint8_t> depth;
  std::vector<float> log_odds;

  size_t size() const { return depth.size(); }
};

/// The occupied leaves of `tree` (isNodeOccupied), depth-first order.
CellTable occupiedCells(const ClusteredNdtOcTree& tree);
/// The free leaves of `tree`, depth-first order.
FreeCellTable freeCells(const ClusteredNdtOcTree& tree);

/// Centre (m) of the leaf at first finest key `key0` and `depth`, as
/// OcTree::keyToCoord computes it for the leaf's own key.
inline double leafCentre(uint16_t key0, unsigned depth, double resolution) {
  const double cells = static_cast<double>(1u << (16u - depth));
  return (static_cast<double>(key0) - 32768.0 + 0.5 * cells) * resolution;
}

}  // namespace cndt::view
