// cndt export MAP.ot -o OUT: the map in the formats other tools read, chosen
// by the extension of OUT:
//   .ot   octomap::ColorOcTree (stock octovis), coloured by --color
//   .bt   the occupancy as OctoMap's binary tree (writeBinaryConst)
//   .pcd  one point per occupied cell (x y z label cluster occupancy), PCL's format
//   .ply  the same points as PLY
// The map is only read; every output is written crash-safely.

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "Command.h"
#include "Console.h"
#include "Interrupt.h"
#include "OutputPath.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/io/CellCloudExport.h"
#include "cndt_octomap/io/ColorOcTreeExport.h"

namespace cndt::cli {
namespace {

struct ExportArguments {
  std::string map;
  std::string output;
  std::string color = io::toString(io::CellColoring::Label);
  bool all = false;
  bool ascii = false;
  bool quiet = false;
  CLI::Option* color_option = nullptr;
  CLI::Option* all_option = nullptr;
  CLI::Option* ascii_option = nullptr;
};

int runExport(const ExportArguments& a) {
  installInterruptHandler();
  setInterruptOutputs("export", {a.output});
  const std::string ext = extensionOf(a.output);
  if (ext != ".ot" && ext != ".bt" && ext != ".pcd" && ext != ".ply")
    throw UsageError("-o " + a.output + ": unknown output format '" + ext +
                     "' (the extension chooses it: .ot, .bt, .pcd or .ply)");
  if (sameFile(a.map, a.output))
    throw UsageError("-o " + a.output + " names the input map; choose another output file");
  if (ext != ".ot" && (a.color_option->count() > 0 || a.all_option->count() > 0))
    printWarning("--color and --all apply only to .ot (ColorOcTree) output; ignored for " + ext);
  if (ext != ".pcd" && ext != ".ply" && a.ascii_option->count() > 0)
    printWarning("--ascii applies only to .pcd and .ply output; ignored for " + ext);
  checkOutputWritable(a.output);

  const auto tree = readClusteredNdtOcTree(a.map);
  // Checked once the data to write is made, just before the write.
  const auto stopped = [] {
    if (!interruptRequested()) return false;
    reportInterrupted("before writing");
    return true;
  };
  std::string what;
  if (ext == ".ot") {
    io::ColorOcTreeExportOptions options;
    options.coloring = io::cellColoringFromString(a.color);
    options.include_free = a.all;
    const auto colored = io::toColorOcTree(*tree, options);
    if (stopped()) return kExitInterrupted;
    io::writeColorOcTree(*colored, a.output);
    what = "ColorOcTree, " + a.color + " colours, " + std::to_string(colored->getNumLeafNodes()) +
           (a.all ? " leaves" : " occupied leaves") + ", " + std::to_string(colored->size()) + " nodes";
  } else if (ext == ".bt") {
    if (stopped()) return kExitInterrupted;
    tree->writeBinaryConst(a.output);
    what = "OctoMap binary tree, " + std::to_string(tree->size()) + " nodes";
  } else {
    const auto cells = io::occupiedCellPoints(*tree);
    const auto encoding = a.ascii ? io::CloudEncoding::Ascii : io::CloudEncoding::Binary;
    if (stopped()) return kExitInterrupted;
    if (ext == ".pcd")
      io::writeCellsPcd(a.output, cells, encoding);
    else
      io::writeCellsPly(a.output, cells, encoding);
    what = std::string(ext == ".pcd" ? "PCD" : "PLY") + (a.ascii ? " ascii" : " binary") + ", " +
           std::to_string(cells.size()) + " occupied cells";
  }
  reportInterruptDuringWrite();
  if (!a.quiet) std::cout << "wrote " << a.output << " (" << what << ")" << std::endl;
  return kExitOk;
}

CommandRunner setupExport(CLI::App& app) {
  auto a = std::make_shared<ExportArguments>();
  app.add_option("MAP", a->map, "The map to export (a ClusteredNdtOcTree .ot written by `cndt map`)")
      ->required()
      ->type_name("MAP.ot");
  app.add_option("-o,--output", a->output,
                 "The file to write; its extension chooses the format: .ot (octomap::ColorOcTree for octovis), "
                 ".bt (occupancy only, OctoMap binary), .pcd or .ply (one point per occupied cell: NDT mean, "
                 "label, cluster, occupancy)")
      ->required()
      ->type_name("OUT");
  a->color_option =
      app.add_option("--color", a->color,
                     "Colouring of .ot output: label (official SemanticKITTI colour of the majority class), "
                     "cluster (a stable colour per cluster id, unclustered cells grey), membership (ramp over "
                     "the membership delta in [0, 1], unclustered cells grey), occupancy (ramp over the "
                     "occupancy probability in [0, 1])")
          ->check(CLI::IsMember({"label", "cluster", "membership", "occupancy"}))
          ->capture_default_str();
  a->all_option = app.add_flag("--all", a->all,
                               "Include free cells in .ot output (default: occupied cells only)");
  a->ascii_option = app.add_flag("--ascii", a->ascii, "Write .pcd or .ply as text (default: binary)");
  app.add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  app.footer(
      "Examples:\n"
      "  cndt export map.ot -o map-labels.ot               # then: octovis map-labels.ot 16\n"
      "  cndt export map.ot -o map-clusters.ot --color cluster\n"
      "  cndt export map.ot -o map.bt                      # octomap-tools (convert_octree, ...)\n"
      "  cndt export map.ot -o cells.ply");
  return [a] { return runExport(*a); };
}

[[maybe_unused]] const bool registered = registerCommand(
    {"export", "Export a map: ColorOcTree .ot for octovis, .bt for octomap-tools, .pcd/.ply of the cells", 20,
     &setupExport});

}  // namespace
}  // namespace cndt::cli
