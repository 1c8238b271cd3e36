#pragma once
// Export of a ClusteredNdtOcTree as an octomap::ColorOcTree, the coloured
// tree that stock octovis opens (File > Open, or `octovis FILE.ot`).
//
// The export keeps the map's tree structure as it is (depths, pruned leaves,
// log-odds); only the colour is derived from the payload. Inner nodes take
// the maximum occupancy and the average colour of their exported children,
// as ColorOcTree::updateInnerOccupancy does. The map is read, never modified.

#include <octomap/ColorOcTree.h>

#include <memory>
#include <string>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/io/MapColors.h"

namespace cndt::io {

struct ColorOcTreeExportOptions {
  CellColoring coloring = CellColoring::Label;
  /// Export free leaves too (coloured like occupied ones); default: only
  /// occupied leaves, which is what one wants to look at.
  bool include_free = false;
};

/// The colour a leaf gets under `coloring`.
Rgb cellColor(const ClusteredNdtOcTreeNode& leaf, CellColoring coloring);

/// The coloured copy; its occupancy and clamping parameters are the map's
/// OctoMap parameters.
std::unique_ptr<octomap::ColorOcTree> toColorOcTree(const ClusteredNdtOcTree& tree,
                                                    const ColorOcTreeExportOptions& options = {});

/// Writes toColorOcTree(tree, options) as an .ot file crash-safely
/// (temporary file + rename); throws cndt::FileError.
void writeColorOcTree(const ClusteredNdtOcTree& tree, const std::string& path,
                      const ColorOcTreeExportOptions& options = {});
/// Writes an already coloured tree as an .ot file, crash-safely.
void writeColorOcTree(const octomap::ColorOcTree& colored, const std::string& path);

}  // namespace cndt::io
