// cndt view MAP.ot [OTHER.ot] -o view.html: one self-contained HTML page that
// draws the map in any current browser opened from disk (labels, clusters,
// membership, occupancy, Gaussians, every cell's payload on a click), or a
// map and the same map after an update with what the update removed.
// The maps are only read; the page is written crash-safely.

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "Command.h"
#include "Console.h"
#include "OutputPath.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/SemanticKittiLabels.h"
#include "cndt_octomap/view/ViewPage.h"

namespace cndt::cli {
namespace {

struct ViewArguments {
  std::string map;
  std::string other;
  std::string output;
  std::string title;
  bool free = false;
  int compression = 6;
  size_t lod_boxes = 4096;
  bool quiet = false;
};

std::string objectName(const view::RemovedObject& o) {
  const SemanticLabel* l = findSemanticLabel(o.label);
  const std::string name = l ? l->name : "class " + std::to_string(o.label);
  switch (o.kind) {
    case view::RemovedObject::Kind::Instance: return name + " " + std::to_string(o.instance);
    case view::RemovedObject::Kind::Cluster: return name + " (cluster " + std::to_string(o.cluster) + ")";
    case view::RemovedObject::Kind::Class: return "other " + name + " cells";
  }
  return name;
}

std::string describeLevels(const view::ViewMapSummary& m) {
  if (m.lod_levels.empty()) return "none needed";
  std::string s;
  for (const auto& [depth, boxes] : m.lod_levels)
    s += (s.empty() ? "" : ", ") + std::string("depth ") + std::to_string(depth) + " (" + std::to_string(boxes) +
         " boxes)";
  return s;
}

int runView(const ViewArguments& a) {
  const std::string ext = extensionOf(a.output);
  if (ext != ".html" && ext != ".htm")
    throw UsageError("-o " + a.output + ": the page must be an .html file");
  for (const std::string& input : {a.map, a.other})
    if (!input.empty() && sameFile(input, a.output))
      throw UsageError("-o " + a.output + " names an input map; choose another output file");
  if (!a.other.empty() && sameFile(a.map, a.other))
    printWarning(a.other + " is the same file as " + a.map + ": nothing can have changed");
  checkOutputWritable(a.output);
  // Stage lines on stderr: a map of millions of cells takes seconds per stage.
  auto stage = [&](const std::string& what) {
    if (!a.quiet) std::cerr << "cndt view: " << what << std::endl;
  };

  stage("reading " + a.map);
  const auto first = readClusteredNdtOcTree(a.map);
  std::unique_ptr<ClusteredNdtOcTree> second;
  std::vector<view::ViewMap> maps = {{first.get(), std::filesystem::path(a.map).filename().string()}};
  if (!a.other.empty()) {
    stage("reading " + a.other);
    second = readClusteredNdtOcTree(a.other);
    if (std::abs(second->getResolution() - first->getResolution()) > 1e-9)
      throw InputError(a.other, "resolution " + formatNumber(second->getResolution()) + " m differs from " + a.map +
                                    "'s " + formatNumber(first->getResolution()) +
                                    " m: the maps cannot be compared cell by cell");
    maps.push_back({second.get(), std::filesystem::path(a.other).filename().string()});
    if (maps[1].name == maps[0].name) {  // same name in two folders: say which is which
      maps[0].name = a.map;
      maps[1].name = a.other;
    }
  }
  view::ViewPageOptions options;
  options.include_free = a.free;
  options.compression_level = a.compression;
  options.lod.max_boxes = a.lod_boxes;
  options.title = a.title;
  stage(std::string("writing ") + a.output + (maps.size() == 2 ? " (cells, changes, levels of detail)" : " (cells, levels of detail)"));
  const view::ViewPageSummary s = view::writeViewPage(a.output, maps, options);
  if (a.quiet) return kExitOk;

  std::ostream& out = std::cout;
  size_t cells = 0;
  for (const auto& m : s.maps) cells += m.occupied_cells + m.free_cells;
  out << "page:      " << a.output << " (" << formatBytes(static_cast<double>(s.page_bytes)) << ", "
      << maps.size() << (maps.size() == 1 ? " map" : " maps") << ")\n";
  for (size_t i = 0; i < maps.size(); ++i) {
    const view::ViewMapSummary& m = s.maps[i];
    out << "map " << i + 1 << ":     " << (i == 0 ? a.map : a.other) << ": " << m.occupied_cells << " occupied cells";
    if (a.free) out << ", " << m.free_cells << " free";
    out << ", " << m.clusters << " clusters; coarser levels: " << describeLevels(m) << "\n";
  }
  char per_cell[64];
  std::snprintf(per_cell, sizeof per_cell, "%.1f", cells ? 4.0 / 3.0 * static_cast<double>(s.deflated_bytes) / cells : 0.0);
  out << "cell data: " << formatBytes(static_cast<double>(s.cell_bytes)) << " packed, "
      << formatBytes(static_cast<double>(s.deflated_bytes)) << " deflated (" << per_cell
      << " bytes per cell in the page)\n";
  if (s.diff) {
    const view::MapDiff& d = *s.diff;
    out << "removed:   " << d.removed << " cells occupied in " << a.map << " are not occupied in " << a.other << "\n";
    out << "added:     " << d.added << " cells occupied in " << a.other << " are not occupied in " << a.map << "\n";
    out << "kept:      " << d.kept << " cells occupied in both\n";
    size_t listed = 0;
    for (const view::RemovedObject& o : d.removed_objects) {
      if (o.kind == view::RemovedObject::Kind::Class) continue;
      if (listed++ == 0) out << "removed objects (cells removed of the object's cells in " << a.map << "):\n";
      if (listed > 12) {
        out << "  ... (all of them in the page)\n";
        break;
      }
      out << "  " << objectName(o) << ": " << o.removed << " of " << o.cells << "\n";
    }
  }
  std::error_code ec;
  const auto absolute = std::filesystem::absolute(a.output, ec);
  out << "open it in a browser: file://" << (ec ? a.output : absolute.lexically_normal().string()) << std::endl;
  return kExitOk;
}

CommandRunner setupView(CLI::App& app) {
  auto a = std::make_shared<ViewArguments>();
  app.add_option("MAP", a->map, "The map to show (a ClusteredNdtOcTree .ot written by `cndt map`)")
      ->required()
      ->type_name("MAP.ot");
  app.add_option("OTHER", a->other,
                 "Optional: the same map after an update (`cndt map --update MAP.ot`); the page then shows the cells "
                 "only in MAP (removed), only in OTHER (added) and the rest dimmed, with a list of the objects "
                 "that lost cells")
      ->type_name("OTHER.ot");
  app.add_option("-o,--output", a->output,
                 "The page to write (.html): one file with everything in it (three.js, the viewer, the cells), "
                 "opened from disk by any current browser, no server or network needed")
      ->required()
      ->type_name("VIEW.html");
  app.add_flag("--free", a->free,
               "Include the free leaves (drawn on demand with F); they are most of a map's leaves, so the page grows");
  app.add_option("--title", a->title, "Page title (default: \"cndt view: \" and the map names)");
  app.add_option("--compression", a->compression, "zlib level of the cell data: 0 (none, fastest) to 9 (smallest)")
      ->check(CLI::Range(0, 9))
      ->capture_default_str();
  app.add_option("--lod-boxes", a->lod_boxes,
                 "Level of detail: coarser levels from the octree's inner nodes (depth 15, 14, ...) are added while "
                 "the finer level has more than this many boxes")
      ->check(CLI::Range(size_t{16}, size_t{1} << 30))
      ->capture_default_str();
  app.add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  app.footer(
      "Examples:\n"
      "  cndt view map.ot -o map.html                    # then open map.html in a browser\n"
      "  cndt view before.ot after.ot -o changes.html    # what `cndt map --update` removed and added\n"
      "In the page: left drag rotates, right drag pans, the wheel zooms, a click shows a cell's payload; "
      "the keys are listed on screen (H hides them).");
  return [a] { return runView(*a); };
}

[[maybe_unused]] const bool registered = registerCommand(
    {"view", "Write a self-contained HTML page that shows a map, or what an update removed, in a browser", 25,
     &setupView});

}  // namespace
}  // namespace cndt::cli
