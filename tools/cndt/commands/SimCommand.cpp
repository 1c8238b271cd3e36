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
#include "Interrupt.h"
#include "OutputPath.h"
#include "Progress.h"
#include "StagedFolder.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/eval/DynamicMapExport.h"
#include "cndt_octomap/sim/GroundTruth.h"
#include "cndt_octomap/sim/PoseError.h"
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
  std::string pose_error = "none";
  sim::PoseErrorSettings pose_error_settings;
  double odometry_noise_m = sim::OdometryErrorSettings{}.along_sd_m;
};

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string presetList() {
  std::ostringstream s;
  const auto presets = sim::scenarioPresets();
  for (size_t i = 0; i < presets.size(); ++i) s << (i ? ", " : "") << presets[i];
  return s.str();
}

// Thrown from the scan loop when a signal asks to stop: scans done.
struct Stopped {
  size_t done;
};

// OUT/NN/{pcd/NNNNNN.pcd, gt_cloud.pcd} per traversal: the DynamicMap
// Benchmark's layout, points in the world frame as the LiDAR saw them.
std::vector<std::string> writeDynamicMapScenario(const sim::Scenario& scenario, const SimArguments& a,
                                                 const std::string& root, ScanProgress& progress) {
  eval::DynamicMapExportSettings settings;
  settings.ground_truth.max_range_m = a.gt_max_range_m;
  std::vector<std::string> dirs;
  size_t done = 0;
  sim::SimulatedScan scan;
  for (size_t t = 0; t < scenario.traversals.size(); ++t) {
    const std::string dir = root + "/" + scenario.traversals[t].sequence;
    eval::DynamicMapExporter exporter(dir, settings);
    // The layout has no sensor frame: the scans go into the world by the
    // reported pose, as a user's input would, and gt_cloud.pcd holds the
    // same points with their true labels.
    const std::vector<Eigen::Isometry3d> reported = sim::reportedSensorPoses(scenario, t);
    for (size_t k = 0; k < scenario.traversals[t].scans; ++k) {
      sim::simulateScan(scenario, t, k, scan);
      octomap::Pointcloud world;
      world.reserve(scan.points.size());
      for (const auto& p : scan.points) {
        const Eigen::Vector3d w = reported[k] * p.head<3>().cast<double>();
        world.push_back(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z()));
      }
      exporter.addScan(world, scan.labels, {}, reported[k]);
      progress.update(++done);
      if (interruptRequested()) throw Stopped{done};
    }
    exporter.finish();
    dirs.push_back(scenario.traversals[t].sequence);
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
  scenario.pose_error = a.pose_error_settings;
  scenario.pose_error.odometry.along_sd_m = a.odometry_noise_m;
  scenario.pose_error.odometry.across_sd_m = 0.5 * a.odometry_noise_m;
  scenario.pose_error.kind = sim::parsePoseErrorKind(a.pose_error);
  checkOutputFolder(a.out);  // as for every output: the folder it goes in must exist
  installInterruptHandler();
  // Written into a folder beside OUT and moved into place once complete: an
  // interrupted run leaves OUT as it was.
  StagedFolder staged(a.out);
  setInterruptOutputs("sim", {a.out}, "the next cndt sim on " + a.out + " removes " + staged.path());
  size_t total = 0;
  for (const auto& t : scenario.traversals) total += t.scans;
  ScanProgress progress(total, ScanProgress::styleFor(a.quiet), "sim");
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> dirs;  // relative to OUT
  try {
    if (a.format == "dynamicmap") {
      dirs = writeDynamicMapScenario(scenario, a, staged.path(), progress);
    } else {
      sim::writeScenario(scenario, staged.path(), [&](size_t done, size_t) {
        progress.update(done);
        if (interruptRequested()) throw Stopped{done};
      });
      for (size_t t = 0; t < scenario.traversals.size(); ++t)
        dirs.push_back(sim::sequenceDirectory(".", scenario, t).substr(2));  // without "./"
    }
  } catch (const Stopped& stopped) {
    progress.finish();
    reportInterrupted("after " + std::to_string(stopped.done) + " of " + std::to_string(total) + " scans");
    return kExitInterrupted;
  }
  progress.finish();
  if (interruptRequested()) {
    reportInterrupted("after all " + std::to_string(total) + " scans, before moving them into place");
    return kExitInterrupted;
  }
  if (a.format == "dynamicmap")
    staged.commit({}, dirs, {"pcd", "gt_cloud.pcd"});
  else
    staged.commit({"scenario.txt"}, dirs,
                  {"velodyne", "labels", "poses.txt", "poses_groundtruth.txt", "calib.txt", "times.txt", "objects.csv",
                   "boxes.csv"});
  reportInterruptDuringWrite();
  for (std::string& dir : dirs) dir = a.out + "/" + dir;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostream& out = std::cout;
  out << "preset " << a.preset << ", seed " << a.seed << ": " << total << " scans in "
      << formatDuration(seconds) << " (" << static_cast<long>(total / std::max(seconds, 1e-9))
      << " scans/s)\n";
  if (scenario.pose_error.kind != sim::PoseErrorKind::None)
    out << "pose error " << sim::describePoseError(scenario.pose_error) << '\n';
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
  app.add_option("-o,--output", a->out,
                 "Output folder; sequences go to OUT/sequences/NN (kitti) or OUT/NN (dynamicmap). Written into "
                 "OUT.tmp.PID.N beside it and moved into place when complete: an interrupted run leaves OUT as it was")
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
                 "sensor pose (the reported one with --pose-error), and OUT/NN/gt_cloud.pcd, intensity 1 for dynamic points)")
      ->check(CLI::IsMember({"kitti", "dynamicmap"}))
      ->capture_default_str();
  app.add_option("--gt-max-range", a->gt_max_range_m,
                 "dynamicmap: gt_cloud.pcd holds the points within this of their scan's sensor (m; 0: all)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  sim::OdometryErrorSettings& odo = a->pose_error_settings.odometry;
  sim::SlamErrorSettings& slam = a->pose_error_settings.slam;
  app.add_option("--pose-error", a->pose_error,
                 "Error of the poses written out (the scans are always taken from the true poses): none; slam, "
                 "a loop-closing SLAM's bounded, slowly varying error with per-scan jitter (typically 0.3-2 m over "
                 "100 m); odometry, integrated noisy relative motions whose error grows with distance (about 1 % "
                 "of it). The first pose is exact. kitti: poses.txt reported, poses_groundtruth.txt true; "
                 "dynamicmap: points and VIEWPOINT by the reported pose")
      ->check(CLI::IsMember({"none", "slam", "odometry"}))
      ->capture_default_str();
  app.add_option("--pose-error-scale", a->pose_error_settings.scale,
                 "Multiplies every pose-error magnitude (0: the true poses)")
      ->check(CLI::Range(0.0, 1e3))
      ->capture_default_str();
  app.add_option("--odometry-noise", a->odometry_noise_m,
                 "odometry: per-scan translation noise along the motion (m, sd); across it and vertically half this")
      ->check(CLI::Range(0.0, 1e3))
      ->capture_default_str();
  app.add_option("--odometry-scale-error", odo.scale_error,
                 "odometry: travelled distance reported (1 + this) times too long")
      ->check(CLI::Range(-0.5, 0.5))
      ->capture_default_str();
  app.add_option("--odometry-yaw-drift", odo.yaw_random_walk_deg,
                 "odometry: per-scan heading random walk (deg, sd); a bias of " + number(odo.yaw_bias_deg) +
                     " deg per scan comes on top")
      ->check(CLI::Range(0.0, 90.0))
      ->capture_default_str();
  app.add_option("--slam-scale-error", slam.scale_sd,
                 "slam: sd of the slowly varying scale error on travelled distance (fraction)")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  app.add_option("--slam-heading-error", slam.heading_sd_deg,
                 "slam: sd of the slowly varying heading error (deg; scale and heading correlation length " +
                     number(slam.correlation_length_m) + " m, position pulled back over " +
                     number(slam.bound_length_m) + " m)")
      ->check(CLI::Range(0.0, 90.0))
      ->capture_default_str();
  app.add_option("--slam-jitter", slam.jitter_sd_m, "slam: per-scan white position noise along each axis (m, sd)")
      ->check(CLI::Range(0.0, 1e3))
      ->capture_default_str();
  app.add_flag("-q,--quiet", a->quiet, "No progress output");
  app.footer(
      "Writes (--format kitti) velodyne/*.bin, labels/*.label (class | instance << 16), poses.txt, calib.txt and "
      "times.txt (and with --pose-error poses_groundtruth.txt) exactly as SemanticKITTI defines them, plus the ground truth: objects.csv (class, "
      "instance, motion, status static/moving/left/arrived, scans present, box size) and boxes.csv "
      "(each object's box per scan, world frame). All sequences of a preset share one world frame, "
      "so a map of 00 can be updated with 01. The LiDAR is modelled on a Velodyne HDL-64E: 64 beams "
      "from +2 to -24.8 deg, 2000 azimuth steps, 10 Hz, 120 m, range noise 0.02 m, 2% dropouts. "
      "--format dynamicmap writes the same scans in the DynamicMap Benchmark's layout instead: `cndt map OUT/00`, "
      "`cndt clean OUT/00 -o OUT/00/cndt_output.pcd` and `cndt eval benchmark --gt OUT/00/gt_cloud.pcd ...` "
      "read it, and so does DUFOMap's dufomap_run. --pose-error slam|odometry writes poses as a user is given them "
      "(docs/evaluation.md, 'Simulated pose error'): with kitti the scan files stay byte for byte the same and only "
      "poses.txt changes; with dynamicmap the world-frame points and VIEWPOINT move with the reported pose.");
  return [a] { return runSim(*a); };
}

[[maybe_unused]] const bool registered = registerCommand(
    {"sim", "Simulate a labelled urban scene with ground truth (SemanticKITTI layout)", 40, &setupSim});

}  // namespace
}  // namespace cndt::cli
