#pragma once
// Coarser views of the occupied cells from the octree's inner nodes, for a
// viewer that draws the whole map at once: at level d every inner node of
// depth d with an occupied leaf below it becomes one box of its size (and an
// occupied leaf shallower than d stays itself). A box carries what its cells
// have most of, so that label or cluster colours survive zooming out.
//
// Boxes come in the depth-first order of CellTable, so every level splits
// into the same spatial chunks as the leaves.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/view/MapDiff.h"

namespace cndt::view {

struct LodLevel {
  unsigned depth = 16;
  std::vector<uint16_t> key;    ///< 3 per box: first finest key of the node
  std::vector<uint8_t> box_depth;  ///< depth of the node (== depth, or less for a pruned leaf)
  std::vector<float> log_odds;  ///< the node's own log-odds (the maximum of its children)
  std::vector<uint32_t> cells;  ///< occupied finest cells below (saturates at 2^32 - 1)
  std::vector<uint16_t> label;  ///< the majority class of those cells (ties: lower id)
  std::vector<uint32_t> cluster;    ///< the cluster most of them are in (0: most are in none)
  std::vector<float> membership;    ///< mean membership of the clustered ones (0: none)
  /// With a diff: how many of those cells changed (were removed, in the
  /// first map, or added, in the second); empty without a diff.
  std::vector<uint32_t> changed;

  size_t size() const { return box_depth.size(); }
};

struct LodOptions {
  /// Coarser levels are added (depth 15, 14, ...) while the finer one has
  /// more boxes than this, down to depth `min_depth`.
  size_t max_boxes = 4096;
  unsigned min_depth = 8;
};

/// Levels from fine to coarse (none for a map of at most max_boxes leaves).
/// `changes`, when given, is the change of each occupied leaf in
/// occupiedCells(tree) order (a CellTableDiff's first or second).
std::vector<LodLevel> levelsOfDetail(const ClusteredNdtOcTree& tree, const LodOptions& options = {},
                                     const std::vector<CellChange>* changes = nullptr);

}  // namespace cndt::view
