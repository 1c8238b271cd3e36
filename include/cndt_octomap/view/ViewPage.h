#pragma once
// The page `cndt view` writes: one self-contained HTML file that any current
// browser opens from disk (no server, no network) and that draws one map, or
// a map and the same map after an update with what the update removed and
// added. three.js and the viewer's scripts are inlined; the cells travel as
// packed typed arrays (deflate + base64, see docs/viewer.md for the layout),
// with coarser levels from the octree's inner nodes for zoomed-out views.

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/view/LevelOfDetail.h"
#include "cndt_octomap/view/MapDiff.h"

namespace cndt::view {

struct ViewPageOptions {
  /// Free leaves too (drawn on demand in the page). Off by default: most
  /// leaves of a map are free, and the page grows with them.
  bool include_free = false;
  /// zlib level of the cell data: 0 (stored) to 9 (smallest, slowest).
  int compression_level = 6;
  LodOptions lod;
  /// The page title; empty: "cndt view: " and the map names.
  std::string title;
};

/// A map to show and the name the page gives it (usually its file name).
struct ViewMap {
  const ClusteredNdtOcTree* tree = nullptr;
  std::string name;
};

struct ViewMapSummary {
  size_t occupied_cells = 0;
  size_t free_cells = 0;  ///< written (0 without include_free)
  size_t clusters = 0;    ///< distinct cluster ids among the occupied cells
  std::vector<std::pair<unsigned, size_t>> lod_levels;  ///< (depth, boxes), fine to coarse
};

struct ViewPageSummary {
  std::vector<ViewMapSummary> maps;
  size_t cell_bytes = 0;      ///< packed cell data before compression
  size_t deflated_bytes = 0;  ///< after deflate (the page holds it in base64)
  size_t page_bytes = 0;      ///< the whole page
  std::optional<MapDiff> diff;  ///< with two maps: the first compared with the second
};

/// Writes the page for one map, or for two (the second is compared with the
/// first: removed, added, kept). Throws std::invalid_argument for no map,
/// more than two, or two of different resolutions.
ViewPageSummary writeViewPage(std::ostream& out, const std::vector<ViewMap>& maps,
                              const ViewPageOptions& options = {});
/// The same into a file, crash-safely (temporary file + rename); throws
/// cndt::FileError if it cannot be written.
ViewPageSummary writeViewPage(const std::string& path, const std::vector<ViewMap>& maps,
                              const ViewPageOptions& options = {});

}  // namespace cndt::view
