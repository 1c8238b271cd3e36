// cndt info MAP.ot: what a saved map holds and how it was made.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

#include "Command.h"
#include "Console.h"
#include "MapStatistics.h"
#include "SettingsText.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::cli {
namespace {

struct InfoArguments {
  std::string map;
};

std::string box(const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  char text[160];
  std::snprintf(text, sizeof(text), "x %.2f to %.2f, y %.2f to %.2f, z %.2f to %.2f m (%.1f x %.1f x %.1f m)",
                lo[0], hi[0], lo[1], hi[1], lo[2], hi[2], hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  return text;
}

int runInfo(const InfoArguments& a) {
  const auto tree = readClusteredNdtOcTree(a.map);
  const MapStatistics s = computeMapStatistics(*tree);
  std::ostream& out = std::cout;
  out << "map:                " << a.map << "\n";
  out << "resolution:         " << formatNumber(tree->getResolution()) << " m\n";
  out << "mode:               " << toString(tree->getUpdateMode()) << "\n";
  out << "scans inserted:     " << tree->scanCount() << "\n";
  out << "sensor model:       " << describeSensorModel(tree->getSensorModel()) << "\n";
  out << "octomap model:      " << describeOctoMapModel(*tree) << "\n";
  // Only c-ndt-om clusters; the saved settings of another mode say nothing.
  if (tree->getUpdateMode() == UpdateMode::ClusteredNdtOm)
    out << "clustering:         " << describeClustering(tree->getClusteringSettings()) << "\n";
  else
    out << "clustering:         off (" << toString(tree->getUpdateMode()) << " mode has no clusters)\n";
  out << "nodes:              " << s.nodes << "\n";
  out << "leaves:             " << s.leaves << " (" << s.occupied_leaves << " occupied, " << s.free_leaves
      << " free)\n";
  char volume[32];
  std::snprintf(volume, sizeof(volume), "%.3f", s.occupied_volume_m3);
  out << "occupied cells:     " << s.occupied_leaves << " (" << volume << " m^3, " << s.occupied_moving
      << " of a moving class)\n";
  out << "cells with payload: " << s.payload_cells << " (" << s.gaussian_cells << " with a Gaussian, "
      << s.clustered_cells << " in clusters)\n";
  out << "clusters:           " << s.clusters << " (largest " << s.largest_cluster << " cells)\n";
  out << "memory:             " << formatBytes(static_cast<double>(s.memory_bytes)) << " (" << s.memory_bytes
      << " bytes)\n";
  out << "bounding box:       " << (s.has_leaves ? box(s.min, s.max) : "(empty map)") << "\n";
  out << "occupied box:       " << (s.has_occupied ? box(s.occupied_min, s.occupied_max) : "(no occupied cells)")
      << "\n";
  out << "occupied cells per majority label:\n";
  std::vector<std::pair<uint16_t, size_t>> rows(s.occupied_per_class.begin(), s.occupied_per_class.end());
  std::stable_sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) { return x.second > y.second; });
  if (rows.empty()) out << "  (none)\n";
  for (const auto& [label, cells] : rows) {
    char line[96];
    std::snprintf(line, sizeof(line), "  %5u  %-20s %zu\n", static_cast<unsigned>(label),
                  className(label).c_str(), cells);
    out << line;
  }
  out.flush();
  return kExitOk;
}

CommandRunner setupInfo(CLI::App& app) {
  auto a = std::make_shared<InfoArguments>();
  app.add_option("MAP", a->map, "A ClusteredNdtOcTree map (.ot written by `cndt map`)")
      ->required()
      ->type_name("MAP.ot");
  app.footer(
      "Prints resolution, update mode and every saved parameter, node and leaf counts, occupied cells "
      "(in total and per majority label), clusters, memory and the metric bounding boxes.");
  return [a] { return runInfo(*a); };
}

[[maybe_unused]] const bool registered =
    registerCommand({"info", "Describe a map: settings, cells, labels, clusters, memory, extent", 30, &setupInfo});

}  // namespace
}  // namespace cndt::cli
