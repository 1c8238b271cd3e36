// cndt clean INPUT... -o OUT.pcd [--dynamic DYN.pcd]: builds the map of the
// inputs exactly as `cndt map` does (or reads one, --map), then keeps or
// removes every input point by that final map (cndt::eval::classifyPoints):
// OUT holds the points it keeps -- the static world, the DynamicMap
// Benchmark's <method>_output.pcd -- and DYN the ones it removes. Kept plus
// removed are the input, point for point.
//
// By default the map is built with the cleaning settings (MapArguments::
// cleaning): with pose refinement, each scan is classified where the map put
// it, and written as it came in.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "Command.h"
#include "Console.h"
#include "Interrupt.h"
#include "MapBuild.h"
#include "OutputPath.h"
#include "Progress.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/eval/PointClassification.h"
#include "cndt_octomap/io/PointCloudPcd.h"
#include "cndt_octomap/registration/PoseRefiner.h"
#include "options/ClassifyOptions.h"

namespace cndt::cli {
namespace {

struct CleanArguments {
  MapArguments map;  // INPUT... and every option of `cndt map` but -o
  std::string output;
  std::string dynamic;
  std::string existing_map;
  std::string save_map;
  ClassifyOptions classify;
};

void checkPcdOutput(const std::string& option, const std::string& path) {
  if (extensionOf(path) != ".pcd") throw UsageError(option + " " + path + ": the cloud is written as .pcd");
  checkOutputWritable(path);
}

void checkArguments(const CleanArguments& a) {
  checkPcdOutput("-o", a.output);
  if (!a.dynamic.empty()) {
    checkPcdOutput("--dynamic", a.dynamic);
    if (a.dynamic == a.output || sameFile(a.dynamic, a.output))
      throw UsageError("--dynamic " + a.dynamic + ": names the same file as -o");
  }
  if (!a.save_map.empty()) {
    if (extensionOf(a.save_map) != ".ot") throw UsageError("--save-map " + a.save_map + ": a map is written as .ot");
    checkOutputWritable(a.save_map);
  }
  if (a.existing_map.empty()) return;
  const MapArguments& m = a.map;
  if (!m.update.empty() || m.mode_option->count() > 0 || m.resolution_option->count() > 0 || m.sensor.anyGiven() ||
      m.clustering.anyGiven() || !a.save_map.empty() || m.refine_poses || !m.trajectory.empty())
    throw UsageError("--map " + a.existing_map +
                     ": classifies with that map as it is; --update, --mode, --resolution, --save-map, "
                     "--refine-poses, --trajectory and the sensor-model and clustering options do not apply");
}

struct Split {
  io::PointCloudData kept, removed;
  size_t nonfinite = 0;
};

// Every chosen scan of every input, classified by the final map; with
// `corrections` (one per scan, in order) where the map put it.
bool classifyInputs(const ClusteredNdtOcTree& map, const std::vector<Input>& inputs,
                    const std::vector<Eigen::Isometry3d>& corrections, const eval::ClassifySettings& settings,
                    bool quiet, Split& split) {
  size_t total = 0;
  bool labelled = true;
  for (const Input& in : inputs) {
    total += in.positions.size();
    labelled = labelled && in.source->hasLabels();
  }
  installInterruptHandler();
  ScanProgress progress(total, ScanProgress::styleFor(quiet), "clean");
  size_t done = 0;
  for (const Input& in : inputs)
    for (size_t position : in.positions) {
      if (interruptRequested()) {
        progress.finish();
        reportInterrupted("after classifying " + std::to_string(done) + " of " + std::to_string(total) + " scans");
        return false;
      }
      const io::Scan scan = in.source->read(position);
      split.nonfinite += scan.skipped_nonfinite;
      std::vector<uint8_t> kept;
      if (corrections.empty()) {
        kept = eval::classifyPoints(map, scan.points, settings);
      } else {
        octomap::Pointcloud in_map = scan.points;
        registration::moveRigidly(in_map, corrections[done]);
        kept = eval::classifyPoints(map, in_map, settings);
      }
      const bool with_labels = labelled && scan.labels.size() == scan.points.size();
      for (size_t i = 0; i < kept.size(); ++i) {
        io::PointCloudData& to = kept[i] ? split.kept : split.removed;
        to.points.push_back(scan.points[i]);
        if (with_labels) to.labels.push_back(scan.labels[i]);
      }
      progress.update(++done);
    }
  progress.finish();
  // A label field only when every point has a label.
  for (io::PointCloudData* c : {&split.kept, &split.removed})
    if (c->labels.size() != c->points.size()) c->labels.clear();
  return true;
}

int runClean(const CleanArguments& a) {
  installInterruptHandler();
  setInterruptOutputs("clean", {a.output, a.dynamic, a.save_map});
  checkArguments(a);
  const auto start = std::chrono::steady_clock::now();
  std::vector<Input> inputs;
  std::unique_ptr<ClusteredNdtOcTree> map;
  Totals totals;
  if (a.existing_map.empty()) {
    map = setUpMapTree(a.map);
    inputs = openMapInputs(a.map);
    if (!a.map.quiet)
      for (const Input& in : inputs)
        std::cerr << "cndt clean: " << in.source->describe() << ", mapping " << in.positions.size() << "\n";
    const auto refiner = makePoseRefiner(a.map, *map);
    if (!insertMapInputs(*map, inputs, totals, a.map.quiet, refiner.get())) return kExitInterrupted;
    checkNotEmpty(a.map, *map, totals);
  } else {
    map = readClusteredNdtOcTree(a.existing_map);  // FileError / MapFormatError name the file
    inputs = openMapInputs(a.map);
  }

  Split split;
  if (!classifyInputs(*map, inputs, totals.corrections, a.classify.settings(a.map.threads.threads()), a.map.quiet,
                      split))
    return kExitInterrupted;
  if (!a.existing_map.empty() && split.nonfinite > 0)
    printWarning("skipped " + std::to_string(split.nonfinite) + " NaN/Inf points of the inputs");
  if (interruptRequested()) {
    reportInterrupted("after classifying every scan, before writing");
    return kExitInterrupted;
  }
  io::writePointCloudPcd(a.output, split.kept);
  if (!a.dynamic.empty()) io::writePointCloudPcd(a.dynamic, split.removed);
  if (!a.save_map.empty()) map->write(a.save_map);
  reportInterruptDuringWrite();

  if (a.map.quiet) return kExitOk;
  const size_t kept = split.kept.points.size(), removed = split.removed.points.size();
  const double all = static_cast<double>(std::max<size_t>(1, kept + removed));
  char share[64];
  std::snprintf(share, sizeof(share), "%.2f %%", 100.0 * static_cast<double>(kept) / all);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostream& out = std::cout;
  out << "map:      " << (a.existing_map.empty() ? "built from the inputs" : a.existing_map) << " ("
      << toString(map->getUpdateMode()) << ", resolution " << formatNumber(map->getResolution()) << " m"
      << (a.save_map.empty() ? "" : ", saved as " + a.save_map) << ")\n"
      << "kept:     " << kept << " points (" << share << ") -> " << a.output << "\n"
      << "removed:  " << removed << " points" << (a.dynamic.empty() ? "" : " -> " + a.dynamic) << "\n"
      << "time:     " << formatDuration(seconds) << "\n";
  return kExitOk;
}

CommandRunner setupClean(CLI::App& app) {
  auto a = std::make_shared<CleanArguments>();
  addMapInputOption(app, a->map);
  app.add_option("-o,--output", a->output,
                 "The points the final map keeps (world frame, x y z [label]; binary PCD, written crash-safely); "
                 "for the DynamicMap Benchmark name it <method>_output.pcd")
      ->required()
      ->type_name("OUT.pcd");
  app.add_option("--dynamic", a->dynamic, "Also write the points the final map removes here")
      ->type_name("DYN.pcd");
  app.add_option("--map", a->existing_map,
                 "Classify with this saved map instead of building one from the inputs")
      ->type_name("MAP.ot");
  app.add_option("--save-map", a->save_map, "Also write the map built from the inputs (.ot)")->type_name("MAP.ot");
  addMapBuildOptions(app, a->map, true);
  a->classify.addTo(app);
  app.footer(
      "The map is built as `cndt map --cleaning` builds it from the same INPUTs and options (0.2 m, the "
      "cleaning sensor model, each scan registered against the map; --map-defaults: as plain `cndt map`); then "
      "every point of the chosen scans is kept when its cell is occupied in the final map and, in a cell with "
      "a Gaussian, lies within --gaussian-gate of it, removed otherwise. Labels act only through the map "
      "update, never on the points themselves. Kept + removed = the input (NaN/Inf points, which no map holds, "
      "are skipped with a warning). Progress goes to stderr, the summary to stdout.\n"
      "Examples:\n"
      "  cndt clean kitti/sequences/00 --frames 0:79 -o static.pcd --dynamic dynamic.pcd\n"
      "  cndt convert kitti-raw-0005/sequences/00 -o raw && cndt clean raw -o raw/cndt_output.pcd\n"
      "  cndt clean scans/ --map map.ot -o static.pcd");
  return [a] { return runClean(*a); };
}

[[maybe_unused]] const bool registered = registerCommand(
    {"clean", "Keep the points the final map keeps (the static world) and drop the rest: cleaned PCD clouds", 15,
     &setupClean});

}  // namespace
}  // namespace cndt::cli
