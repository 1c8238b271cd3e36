// cndt export MAP.ot -o OUT: the map in the formats other tools read, chosen
// by the extension of OUT:
//   .ot   octomap::ColorOcTree (stock octovis), coloured by --color
//   .bt   the occupancy as OctoMap's binary tree (writeBinaryConst)
//   .pcd  one point per occupied cell (x y z label cluster occupancy), PCL's format
//   .ply  the same points as PLY
//   .pgm  a 2D occupancy grid of a height band, with the .yaml map_server loads
// The map is only read; every output is written crash-safely.

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "Command.h"
#include "Console.h"
#include "Interrupt.h"
#include "OutputPath.h"
#include "options/NumberChecks.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/CellCloudExport.h"
#include "cndt_octomap/io/ColorOcTreeExport.h"
#include "cndt_octomap/io/OccupancyGrid.h"

namespace cndt::cli {
namespace {

struct ExportArguments {
  std::string map;
  std::string output;
  std::string color = io::toString(io::CellColoring::Label);
  bool all = false;
  bool ascii = false;
  bool quiet = false;
  // .pgm: the height band (m, map frame) and the cell thresholds (probabilities)
  std::optional<double> z_min, z_max;
  std::optional<double> occupied_prob, free_prob;
  CLI::Option* color_option = nullptr;
  CLI::Option* all_option = nullptr;
  CLI::Option* ascii_option = nullptr;
  std::vector<CLI::Option*> grid_options;
};

std::string describeGrid(const io::OccupancyGrid2D& grid, const std::string& yaml) {
  std::string band = "band z " + formatNumber(grid.z_min) + " to " + formatNumber(grid.z_max) + " m";
  if (grid.ground_z) band += ", ground at " + formatNumber(*grid.ground_z) + " m";
  return "occupancy grid " + std::to_string(grid.width) + " x " + std::to_string(grid.height) + " pixels at " +
         formatNumber(grid.resolution) + " m, " + std::to_string(grid.count(io::GridCellState::Occupied)) +
         " occupied, " + std::to_string(grid.count(io::GridCellState::Free)) + " free, " +
         std::to_string(grid.count(io::GridCellState::Unknown)) + " unknown; " + band + "; map_server YAML " + yaml;
}

std::string writeGrid(const ExportArguments& a, const ClusteredNdtOcTree& tree) {
  io::GridProjectionSettings settings;
  settings.z_min = a.z_min;
  settings.z_max = a.z_max;
  settings.occupied_threshold = a.occupied_prob;
  settings.free_threshold = a.free_prob;
  io::OccupancyGrid2D grid;
  try {
    grid = io::projectToGrid(tree, settings);
  } catch (const io::EmptyGridError& e) {
    throw InputError(a.map, e.what());
  } catch (const std::invalid_argument& e) {
    // Only the band can be wrong here (the options were checked): one end
    // given, the other derived from the ground, and the two cross.
    throw UsageError("--z-min/--z-max: " + std::string(e.what()));
  }
  io::writeMapServerMap(grid, a.output);
  return describeGrid(grid, io::mapServerYamlPath(a.output));
}

int runExport(const ExportArguments& a) {
  installInterruptHandler();
  setInterruptOutputs("export", {a.output});
  const std::string ext = extensionOf(a.output);
  if (ext != ".ot" && ext != ".bt" && ext != ".pcd" && ext != ".ply" && ext != ".pgm")
    throw UsageError("-o " + a.output + ": unknown output format '" + ext +
                     "' (the extension chooses it: .ot, .bt, .pcd, .ply or .pgm)");
  if (sameFile(a.map, a.output))
    throw UsageError("-o " + a.output + " names the input map; choose another output file");
  if (ext == ".pgm") {
    if (sameFile(a.map, io::mapServerYamlPath(a.output)))
      throw UsageError("-o " + a.output + ": its YAML " + io::mapServerYamlPath(a.output) +
                       " would replace the input map; choose another output name");
    if (a.z_min && a.z_max && !(*a.z_min < *a.z_max))
      throw UsageError("--z-min " + formatNumber(*a.z_min) + " --z-max " + formatNumber(*a.z_max) +
                       ": the height band is empty (z-min must be below z-max)");
    if (a.occupied_prob && a.free_prob && *a.free_prob > *a.occupied_prob)
      throw UsageError("--free-prob " + formatNumber(*a.free_prob) + " is above --occupied-prob " +
                       formatNumber(*a.occupied_prob));
  } else {
    for (const CLI::Option* o : a.grid_options)
      if (o->count() > 0) printWarning(o->get_name() + " applies only to .pgm output; ignored for " + ext);
  }
  if (ext != ".ot" && (a.color_option->count() > 0 || a.all_option->count() > 0))
    printWarning("--color and --all apply only to .ot (ColorOcTree) output; ignored for " + ext);
  if (ext != ".pcd" && ext != ".ply" && a.ascii_option->count() > 0)
    printWarning("--ascii applies only to .pcd and .ply output; ignored for " + ext);
  checkOutputWritable(a.output);
  if (ext == ".pgm") checkOutputWritable(io::mapServerYamlPath(a.output));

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
  } else if (ext == ".pgm") {
    what = writeGrid(a, *tree);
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
                 "label, cluster, occupancy), .pgm (a 2D occupancy grid for navigation: the image, and "
                 "OUT.yaml beside it in ROS map_server's format)")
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
  auto* grid = app.add_option_group("Occupancy grid (.pgm)",
                                    "A pixel per map column (the map's resolution): occupied (0) if an occupied "
                                    "cell in the height band covers it, free (254) if only free cells in the band "
                                    "do, unknown (205) otherwise, as map_saver writes and map_server reads them");
  a->grid_options.push_back(
      grid->add_option("--z-min", a->z_min,
                       "Lowest height of the band (m, map frame). Default: the ground + 0.3 m, the ground "
                       "being the most common height of the occupied cells (the road); an occupied cell "
                       "counts at its points' mean height, any other cell by its voxels' centres")
          ->check(finiteNumber())
          ->type_name("Z")
          ->allow_extra_args(false));
  a->grid_options.push_back(grid->add_option("--z-max", a->z_max,
                                             "Highest height of the band (m, map frame). Default: the ground + "
                                             "2.0 m, above car roofs and a roof-mounted LiDAR")
                                ->check(finiteNumber())
                                ->type_name("Z")
                                ->allow_extra_args(false));
  a->grid_options.push_back(grid->add_option("--occupied-prob", a->occupied_prob,
                                             "Occupancy probability from which a cell is an obstacle. Default: "
                                             "the map's occupancy threshold (0.5 unless the map says otherwise)")
                                ->check(openProbability())
                                ->type_name("P")
                                ->allow_extra_args(false));
  a->grid_options.push_back(grid->add_option("--free-prob", a->free_prob,
                                             "Probability below which a cell is free. Default: --occupied-prob; "
                                             "cells in between count as unobserved")
                                ->check(openProbability())
                                ->type_name("P")
                                ->allow_extra_args(false));
  app.add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  app.footer(
      "Examples:\n"
      "  cndt export map.ot -o map-labels.ot               # then: octovis map-labels.ot 16\n"
      "  cndt export map.ot -o map-clusters.ot --color cluster\n"
      "  cndt export map.ot -o map.bt                      # octomap-tools (convert_octree, ...)\n"
      "  cndt export map.ot -o cells.ply\n"
      "  cndt export map.ot -o street.pgm                  # + street.yaml, for map_server / Nav2\n"
      "  cndt export map.ot -o street.pgm --z-min -1.4 --z-max 0.3");
  return [a] { return runExport(*a); };
}

[[maybe_unused]] const bool registered = registerCommand(
    {"export",
     "Export a map: ColorOcTree .ot for octovis, .bt for octomap-tools, .pcd/.ply of the cells, .pgm + .yaml "
     "2D grid for map_server",
     20,
     &setupExport});

}  // namespace
}  // namespace cndt::cli
