// cndt sim --preset NAME -o DIR: a simulated urban scene with exact ground
// truth, written as SemanticKITTI sequences.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "Command.h"
#include "Console.h"
#include "Progress.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/eval/DynamicMapExport.h"
#include "cndt_octomap/sim/GroundTruth.h"
#include "cndt_octomap/sim/Scenario.h"

namespace cndt::cli {
namespace {

struct SimArguments {
  std::string preset = "lifelong";
  std::string out;
  uint64_t seed = 1;
  size_t scans = 0;
  bool rolling_shutter = false;
  bool quiet = false;
  std::string format = "kitti";
  double gt_max_range_m = 50.0;
};

std::string presetList() {
  std::ostringstream s;
  const auto presets = sim::scenarioPresets();
  for (size_t i = 0; i < presets.size(); ++i) s << (i ? ", " : "") << presets[i];
  return s.str();
}

// OUT/NN/{pcd/NNNNNN.pcd, gt_cloud.pcd} per traversal: the DynamicMap
// Benchmark's layout, points in the world frame as the LiDAR saw them.
std::vector<std::string> writeDynamicMapScenario(const sim::Scenario& scenario, const SimArguments& a,
                                                 ScanProgress& progress) {
  eval::DynamicMapExportSettings settings;
  settings.ground_truth.max_range_m = a.gt_max_range_m;
  std::vector<std::string> dirs;
  size_t done = 0;
  sim::SimulatedScan scan;
  for (size_t t = 0; t < scenario.traversals.size(); ++t) {
    const std::string dir = a.out + "/" + scenario.traversals[t].sequence;
    eval::DynamicMapExporter exporter(dir, settings);
    for (size_t k = 0; k < scenario.traversals[t].scans; ++k) {
      sim::simulateScan(scenario, t, k, scan);
      octomap::Pointcloud world;
      world.reserve(scan.points.size());
      for (const auto& p : scan.points) {
        const Eigen::Vector3d w = scan.T_world_sensor * p.head<3>().cast<double>();
        world.push_back(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z()));
      }
      exporter.addScan(world, scan.labels, {}, scan.T_world_sensor);
      progress.update(++done);
    }
    exporter.finish();
    dirs.push_back(dir);
  }
  return dirs;
}

int runSim(const SimArguments& a) {
  sim::Scenario scenario;
  try {
    scenario = sim::makeScenario(a.preset, a.seed, a.scans);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  scenario.lidar.rolling_shutter = a.rolling_shutter;
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec) throw FileError(a.out, "cannot create the output folder (" + ec.message() + ")");
  size_t total = 0;
  for (const auto& t : scenario.traversals) total += t.scans;
  ScanProgress progress(total, ScanProgress::styleFor(a.quiet), "sim");
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> dirs;
  if (a.format == "dynamicmap") {
    dirs = writeDynamicMapScenario(scenario, a, progress);
  } else {
    sim::writeScenario(scenario, a.out, [&](size_t done, size_t) { progress.update(done); });
    for (size_t t = 0; t < scenario.traversals.size(); ++t) dirs.push_back(sim::sequenceDirectory(a.out, scenario, t));
  }
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostream& out = std::cout;
  out << "preset " << a.preset << ", seed " << a.seed << ": " << total << " scans in "
      << formatDuration(seconds) << " (" << static_cast<long>(total / std::max(seconds, 1e-9))
      << " scans/s)\n";
  for (size_t t = 0; t < scenario.traversals.size(); ++t) {
    const std::string& dir = dirs[t];
    const sim::GroundTruth truth = sim::groundTruth(scenario, t);
    size_t moving = 0, left = 0, arrived = 0;
    for (const auto& o : truth.objects) {
      moving += o.motion == sim::ObjectMotion::Moving;
      left += o.status == sim::ObjectStatus::Left;
      arrived += o.status == sim::ObjectStatus::Arrived;
    }
    out << "  " << dir << ": " << scenario.traversals[t].scans << " scans, " << truth.objects.size()
        << " objects (" << moving << " moving, " << left << " left, " << arrived << " arrived)\n";
  }
  return kExitOk;
}

CommandRunner setupSim(CLI::App& app) {
  auto a = std::make_shared<SimArguments>();
  app.add_option("--preset", a->preset, "Scene to simulate: " + presetList())
      ->capture_default_str()
      ->check(CLI::IsMember(sim::scenarioPresets()));
  app.add_option("-o,--output", a->out, "Output folder; sequences go to OUT/sequences/NN (kitti) or OUT/NN (dynamicmap)")
      ->required()
      ->type_name("DIR");
  app.add_option("--seed", a->seed, "Random seed: the same seed gives the same files, byte for byte")
      ->capture_default_str();
  app.add_option("--scans", a->scans,
                 "Scans per traversal (0: the preset's default); the route grows or shrinks to fit")
      ->capture_default_str();
  app.add_flag("--rolling-shutter", a->rolling_shutter,
               "Motion within the 0.1 s sweep, as a spinning LiDAR sees it: each column is fired "
               "from the sensor pose at its own time and left uncorrected, moving objects are "
               "re-placed 20 times per sweep (default off: every sweep is a snapshot)");
  app.add_option("--format", a->format,
                 "Layout: kitti (SemanticKITTI sequences with ground-truth CSVs) or dynamicmap (the DynamicMap "
                 "Benchmark's: OUT/NN/pcd/NNNNNN.pcd world-frame points with a label field and VIEWPOINT = the "
                 "sensor pose, and OUT/NN/gt_cloud.pcd, intensity 1 for dynamic points)")
      ->check(CLI::IsMember({"kitti", "dynamicmap"}))
      ->capture_default_str();
  app.add_option("--gt-max-range", a->gt_max_range_m,
                 "dynamicmap: gt_cloud.pcd holds the points within this of their scan's sensor (m; 0: all)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app.add_flag("-q,--quiet", a->quiet, "No progress output");
  app.footer(
      "Writes (--format kitti) velodyne/*.bin, labels/*.label (class | instance << 16), poses.txt, calib.txt and "
      "times.txt exactly as SemanticKITTI defines them, plus the ground truth: objects.csv (class, "
      "instance, motion, status static/moving/left/arrived, scans present, box size) and boxes.csv "
      "(each object's box per scan, world frame). All sequences of a preset share one world frame, "
      "so a map of 00 can be updated with 01. The LiDAR is modelled on a Velodyne HDL-64E: 64 beams "
      "from +2 to -24.8 deg, 2000 azimuth steps, 10 Hz, 120 m, range noise 0.02 m, 2% dropouts. "
      "--format dynamicmap writes the same scans in the DynamicMap Benchmark's layout instead: `cndt map OUT/00`, "
      "`cndt clean OUT/00 -o OUT/00/cndt_output.pcd` and `cndt eval benchmark --gt OUT/00/gt_cloud.pcd ...` "
      "read it, and so does DUFOMap's dufomap_run.");
  return [a] { return runSim(*a); };
}

[[maybe_unused]] const bool registered = registerCommand(
    {"sim", "Simulate a labelled urban scene with ground truth (SemanticKITTI layout)", 40, &setupSim});

}  // namespace
}  // namespace cndt::cli
