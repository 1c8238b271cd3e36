// cndt localize --map MAP.ot SEQUENCE -o TRAJ.txt: NDT-MCL localization of
// a sequence's scans in a map, scored by the absolute trajectory error
// against the sequence's own poses. The pipeline: check the outputs can be
// written, load the map and cache its Gaussians, open the sequence, make the
// odometry (simulated from the poses, or read), initialise the filter, run
// one update per scan, write the trajectory and the ATE, print the summary.

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "Command.h"
#include "Console.h"
#include "Interrupt.h"
#include "OutputPath.h"
#include "Progress.h"
#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/Scan.h"
#include "cndt_octomap/localization/Ate.h"
#include "cndt_octomap/localization/NdtMcl.h"
#include "cndt_octomap/localization/Odometry.h"
#include "cndt_octomap/localization/TumTrajectory.h"
#include "options/FrameRange.h"
#include "options/NumberChecks.h"
#include "options/ThreadOptions.h"

namespace cndt::cli {
namespace {

namespace loc = cndt::localization;
constexpr double kDefaultRateHz = 10.0;  // KITTI's LiDAR, when the sequence has no times.txt

struct LocalizeArguments {
  std::string map;
  std::string sequence;
  std::string output;
  std::string ate_output;
  std::string errors_output;
  std::string odometry_file;
  loc::OdometryNoise odometry_noise;
  uint64_t odometry_seed = 1;
  std::vector<double> init_pose;  // x y yaw; empty: the first ground-truth pose
  double lost_threshold_m = 2.0;
  bool quiet = false;
  bool partial_sequence = false;
  loc::NdtMclSettings filter;
  ThreadOptions threads;
  FrameRangeOption frames;
};

// ---- step 1: the sequence -------------------------------------------------------

struct Sequence {
  std::unique_ptr<io::ScanSource> source;
  std::vector<size_t> positions;
  std::vector<double> times_s;  // by frame number, from times.txt
  bool times_from_file = false;
};

// times.txt (KITTI): one time stamp (s) per frame number.
std::vector<double> readTimes(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot be opened");
  std::vector<double> times;
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    double t;
    if (!(fields >> t) || !std::isfinite(t))
      throw InputError(path, "line " + std::to_string(number) + ": expected one time stamp in seconds");
    times.push_back(t);
  }
  return times;
}

Sequence openSequence(const LocalizeArguments& a) {
  Sequence s;
  io::SourceOptions options;
  options.use_labels = false;  // localization needs no labels
  options.partial_sequence = a.partial_sequence;
  s.source = io::openScanSource(a.sequence, options);
  try {
    s.positions = a.frames.select(s.source->size());
  } catch (const std::out_of_range& e) {
    throw InputError(a.sequence, e.what());
  }
  if (s.positions.empty()) throw InputError(a.sequence, "no scans selected");
  const std::string times_path = (std::filesystem::path(a.sequence) / "times.txt").string();
  if (std::filesystem::is_regular_file(times_path)) {
    s.times_s = readTimes(times_path);
    s.times_from_file = true;
  }
  return s;
}

// ---- step 2: the odometry ----------------------------------------------------------

std::vector<Eigen::Isometry3d> readOdometry(const std::string& path, size_t scans) {
  const std::vector<loc::StampedPose> poses = loc::readTumTrajectory(path);
  if (poses.size() < scans)
    throw InputError(path, "holds " + std::to_string(poses.size()) + " poses, but the sequence has " +
                               std::to_string(scans) + " scans (one odometry pose per scan, in order)");
  std::vector<Eigen::Isometry3d> odometry;
  for (size_t k = 0; k < scans; ++k) odometry.push_back(poses[k].pose);
  return odometry;
}

// ---- step 3: the summary -------------------------------------------------------------

std::string fixed(double v, int digits = 3) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, v);
  return buffer;
}

std::string ateLine(const loc::AteResult& r) {
  return "RMSE " + fixed(r.rmse_m) + " m (aligned " + fixed(r.aligned_rmse_m) + " m), mean " + fixed(r.mean_m) +
         " m, median " + fixed(r.median_m) + " m, max " + fixed(r.max_m) + " m, lost " + std::to_string(r.lost) +
         "/" + std::to_string(r.poses) + " (> " + formatNumber(r.lost_threshold_m) + " m)";
}

void writeAteFile(const std::string& path, const loc::AteResult& r, const loc::AteResult& odometry,
                  double updates_per_s, const std::string& map, const std::string& trajectory) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "# ATE of " << trajectory << " against the sequence's poses (2D translation, metres);\n"
        << "# map " << map << ". mean, median, max and lost are of the unaligned errors.\n";
    out << "poses " << r.poses << "\n"
        << "rmse_m " << fixed(r.rmse_m, 6) << "\n"
        << "aligned_rmse_m " << fixed(r.aligned_rmse_m, 6) << "\n"
        << "mean_m " << fixed(r.mean_m, 6) << "\n"
        << "median_m " << fixed(r.median_m, 6) << "\n"
        << "max_m " << fixed(r.max_m, 6) << "\n"
        << "lost " << r.lost << "\n"
        << "lost_fraction " << fixed(r.lost_fraction, 6) << "\n"
        << "lost_threshold_m " << formatNumber(r.lost_threshold_m) << "\n"
        << "alignment_yaw_rad " << fixed(r.alignment_yaw_rad, 6) << "\n"
        << "odometry_rmse_m " << fixed(odometry.rmse_m, 6) << "\n"
        << "odometry_max_m " << fixed(odometry.max_m, 6) << "\n"
        << "updates_per_s " << fixed(updates_per_s, 3) << "\n";
  });
}

// One line per scan: what the ATE is made of, for plots and for finding when
// the filter converged.
void writeErrorsFile(const std::string& path, const std::vector<loc::StampedPose>& trajectory,
                     const std::vector<size_t>& frames, const std::vector<Eigen::Isometry3d>& estimates,
                     const std::vector<Eigen::Isometry3d>& truth, const std::vector<Eigen::Isometry3d>& odometry) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "# scan frame time_s error_m yaw_error_rad odometry_error_m (2D, against the sequence's poses)\n";
    char line[160];
    for (size_t k = 0; k < estimates.size(); ++k) {
      const loc::Pose2 e = loc::planarPart(estimates[k]), t = loc::planarPart(truth[k]),
                       o = loc::planarPart(odometry[k]);
      std::snprintf(line, sizeof(line), "%zu %zu %.6f %.6f %.6f %.6f\n", k, frames[k], trajectory[k].time_s,
                    std::hypot(e.x - t.x, e.y - t.y), loc::wrapAngle(e.yaw - t.yaw), std::hypot(o.x - t.x, o.y - t.y));
      out << line;
    }
  });
}

std::string defaultAtePath(const std::string& trajectory) {
  std::filesystem::path p(trajectory);
  return (p.parent_path() / (p.stem().string() + ".ate.txt")).string();
}

int runLocalize(LocalizeArguments& a) {
  if (a.ate_output.empty()) a.ate_output = defaultAtePath(a.output);
  if (sameFile(a.output, a.map) || sameFile(a.ate_output, a.map))
    throw UsageError("-o " + a.output + ": would overwrite the map");
  if (a.output == a.ate_output || a.output == a.errors_output || a.ate_output == a.errors_output)
    throw UsageError("-o, --ate-out and --errors-out must name different files");
  installInterruptHandler();
  setInterruptOutputs("localize", {a.output, a.ate_output, a.errors_output});
  checkOutputWritable(a.output);
  checkOutputWritable(a.ate_output);
  if (!a.errors_output.empty()) checkOutputWritable(a.errors_output);
  a.filter.threads = a.threads.threads();
  try {
    a.filter.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

  const auto start = std::chrono::steady_clock::now();
  // The map is needed only to cache its Gaussians.
  std::shared_ptr<const loc::MapGaussianGrid> grid;
  double resolution = 0.0;
  {
    const auto tree = readClusteredNdtOcTree(a.map);
    resolution = tree->getResolution();
    grid = std::make_shared<const loc::MapGaussianGrid>(*tree);
  }
  if (grid->size() == 0)
    throw InputError(a.map, "the map has no occupied cell with a Gaussian: NDT-MCL has nothing to match against");

  Sequence seq = openSequence(a);
  const size_t total = seq.positions.size();
  std::vector<Eigen::Isometry3d> odometry;
  if (!a.odometry_file.empty()) odometry = readOdometry(a.odometry_file, seq.source->size());

  if (!a.quiet)
    std::cerr << "cndt localize: " << seq.source->describe() << ", localizing " << total << " in " << a.map
              << " (" << grid->size() << " Gaussians)\n";

  loc::NdtMcl filter(grid, a.filter);
  ScanProgress progress(total, ScanProgress::styleFor(a.quiet), "localize");
  std::vector<loc::StampedPose> trajectory;
  std::vector<Eigen::Isometry3d> truth, odometry_used, estimates;
  std::vector<Eigen::Vector3d> points_sensor;
  std::vector<size_t> frames;
  double filter_s = 0.0;
  loc::OdometrySimulator simulated_odometry(a.odometry_noise, a.odometry_seed);
  for (size_t k = 0; k < total; ++k) {
    if (interruptRequested()) {
      progress.finish();
      reportInterrupted("after " + std::to_string(k) + " of " + std::to_string(total) + " scans");
      return kExitInterrupted;
    }
    const io::Scan scan = seq.source->read(seq.positions[k]);
    truth.push_back(scan.T_world_sensor);
    // The scan's pose is the ground truth; the odometry is made from it (or read).
    const Eigen::Isometry3d T_odom =
        odometry.empty() ? simulated_odometry.next(scan.T_world_sensor) : odometry[seq.positions[k]];
    odometry_used.push_back(T_odom);

    const Eigen::Isometry3d T_sensor_world = scan.T_world_sensor.inverse();
    points_sensor.resize(scan.points.size());
    for (size_t i = 0; i < scan.points.size(); ++i) {
      const octomap::point3d& p = scan.points[i];
      points_sensor[i] = T_sensor_world * Eigen::Vector3d(p.x(), p.y(), p.z());
    }

    const auto update_start = std::chrono::steady_clock::now();
    if (k == 0) {
      Eigen::Isometry3d T_start = scan.T_world_sensor;
      if (!a.init_pose.empty()) {
        const loc::Pose2 given{a.init_pose[0], a.init_pose[1], a.init_pose[2]};
        T_start = loc::toIsometry(given, loc::attitudeOf(scan.T_world_sensor));
      }
      filter.initialize(T_start, T_odom);
    }
    const Eigen::Isometry3d estimate = filter.update(T_odom, points_sensor);
    filter_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - update_start).count();
    estimates.push_back(estimate);

    const size_t frame = scan.index;
    frames.push_back(frame);
    const double t = seq.times_from_file && frame < seq.times_s.size() ? seq.times_s[frame]
                                                                 : static_cast<double>(frame) / kDefaultRateHz;
    trajectory.push_back({t, estimate});
    progress.update(k + 1);
  }
  progress.finish();
  if (interruptRequested()) {
    reportInterrupted("after all " + std::to_string(total) + " scans, before writing");
    return kExitInterrupted;
  }

  const loc::AteResult ate = loc::computeAte(estimates, truth, a.lost_threshold_m);
  const loc::AteResult odometry_ate = loc::computeAte(odometry_used, truth, a.lost_threshold_m);
  const double updates_per_s = filter_s > 0.0 ? static_cast<double>(total) / filter_s : 0.0;

  std::ostringstream header;
  header << "cndt localize: estimated T_world_sensor (LiDAR) of " << a.sequence << " in " << a.map << "\n"
         << "timestamp tx ty tz qx qy qz qw";
  loc::writeTumTrajectory(a.output, trajectory, header.str());
  writeAteFile(a.ate_output, ate, odometry_ate, updates_per_s, a.map, a.output);
  if (!a.errors_output.empty()) writeErrorsFile(a.errors_output, trajectory, frames, estimates, truth, odometry_used);
  reportInterruptDuringWrite();

  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!a.quiet) {
    std::ostream& out = std::cout;
    out << "trajectory: " << a.output << " (" << trajectory.size() << " poses, TUM format; ATE in " << a.ate_output
        << ")\n";
    out << "map:        " << a.map << " (resolution " << formatNumber(resolution) << " m, " << grid->size()
        << " Gaussians)\n";
    out << "filter:     " << a.filter.particles << " particles (" << a.filter.particles * a.filter.initial_oversampling
        << " at initialisation over " << formatNumber(a.filter.init_box_m) << " m x "
        << formatNumber(a.filter.init_box_m) << " m), " << a.filter.threads << " threads, seed " << a.filter.seed
        << "\n";
    out << "odometry:   "
        << (a.odometry_file.empty()
                ? "simulated from the poses (noise " + formatNumber(a.odometry_noise.translation_per_m) + " m/m, " +
                      formatNumber(a.odometry_noise.yaw_per_rad) + " rad/rad, " +
                      formatNumber(a.odometry_noise.yaw_per_m) + " rad/m, seed " + std::to_string(a.odometry_seed) +
                      ")"
                : a.odometry_file)
        << "; its own " << ateLine(odometry_ate) << "\n";
    out << "ATE:        " << ateLine(ate) << "\n";
    out << "time:       " << formatDuration(total_s) << " (" << fixed(updates_per_s, 2)
        << " updates/s in the filter)\n";
    out.flush();
  }
  return kExitOk;
}

CommandRunner setupLocalize(CLI::App& app) {
  auto a = std::make_shared<LocalizeArguments>();
  loc::NdtMclSettings& f = a->filter;
  loc::MotionNoise& m = f.motion;
  app.add_option("SEQUENCE", a->sequence,
                 "The scans to localize, with ground-truth poses: a SemanticKITTI/KITTI sequence folder "
                 "(velodyne/, poses.txt, calib.txt, optional times.txt), or any input `cndt map` reads that "
                 "has poses")
      ->required()
      ->type_name("PATH")
      ->default_str("");
  app.add_option("--map", a->map, "The map to localize in (.ot written by `cndt map`); only its occupied "
                                  "cells with a Gaussian are used")
      ->required()
      ->type_name("MAP.ot");  // a missing file is an input error (exit 1), as for every command
  app.add_option("-o,--output", a->output,
                 "The estimated trajectory (TUM format: timestamp tx ty tz qx qy qz qw, LiDAR pose in the map "
                 "frame; timestamps from times.txt, else frame / 10 Hz)")
      ->required()
      ->type_name("TRAJ.txt");
  app.add_option("--ate-out", a->ate_output, "Where to write the ATE figures (default: TRAJ.ate.txt beside -o)")
      ->type_name("PATH")
      ->default_str("TRAJ.ate.txt");
  app.add_option("--errors-out", a->errors_output,
                 "Also write the error of every scan (scan frame time_s error_m yaw_error_rad odometry_error_m)")
      ->type_name("PATH");
  a->frames.addTo(app);
  app.get_option("--frames")
      ->description("Scans of SEQUENCE to localize: 0-based positions, FIRST to LAST inclusive, every STEP-th "
                    "(default: all scans)");
  app.add_option("--lost-threshold", a->lost_threshold_m, "A scan whose 2D error exceeds this is lost (m)")
      ->check(positiveNumber())
      ->capture_default_str();
  app.add_flag("-q,--quiet", a->quiet, "No progress and no summary (errors and warnings still go to stderr)");
  app.add_flag("--partial-sequence", a->partial_sequence,
               "Open a KITTI SEQUENCE as a partial sequence: velodyne/ holds only the first scans, and poses.txt "
               "may have more lines than there are scans");
  a->threads.addTo(app);
  app.get_option("--threads")
      ->description("Threads scoring the particles (default: all cores, " + std::to_string(availableCores()) +
                    " here); the trajectory does not depend on it");

  CLI::App* odo = app.add_option_group("Odometry", "Where the motion between scans comes from");
  odo->add_option("--odometry", a->odometry_file,
                  "Odometry poses from a file (TUM format, one pose per scan of SEQUENCE in order, any frame "
                  "aligned with gravity). Default: simulated from the sequence's poses with the noise below")
      ->type_name("ODOM.txt");
  odo->add_option("--odom-noise-trans", a->odometry_noise.translation_per_m,
                  "Simulated odometry: std of the x and y error of each increment per metre travelled (m/m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  odo->add_option("--odom-noise-rot", a->odometry_noise.yaw_per_rad,
                  "Simulated odometry: std of the yaw error of each increment per radian turned (rad/rad)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  odo->add_option("--odom-noise-rot-per-m", a->odometry_noise.yaw_per_m,
                  "Simulated odometry: std of the yaw error per metre travelled (rad/m, gyro drift)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  odo->add_option("--odom-seed", a->odometry_seed, "Seed of the simulated odometry noise")->capture_default_str();

  CLI::App* filter = app.add_option_group("NDT-MCL", "The particle filter (Saarinen et al. 2013)");
  filter->add_option("--particles", f.particles, "Particles N")->check(CLI::Range(size_t{1}, size_t{10000000}))
      ->capture_default_str();
  filter->add_option("--seed", f.seed, "Seed of the filter (initialisation, motion noise, resampling)")
      ->capture_default_str();
  filter->add_option("--init-pose", a->init_pose,
                     "Centre of the initialisation: X Y YAW (m, m, rad, map frame). Default: the first scan's "
                     "ground-truth pose")
      ->expected(3)
      ->type_name("X Y YAW")
      ->default_str("");
  filter->add_option("--init-box", f.init_box_m,
                     "Edge of the square around the start over which the initial particles are uniform (m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  filter->add_option("--init-yaw-range", f.init_yaw_range_rad,
                     "Width of the interval of initial headings around the start yaw (rad; 6.283...: all)")
      ->check(CLI::Range(0.0, 6.283185307179586))
      ->capture_default_str();
  filter->add_option("--init-oversampling", f.initial_oversampling,
                     "The initialisation draws this many times N particles; the first update resamples to N")
      ->check(CLI::Range(size_t{1}, size_t{1000}))
      ->capture_default_str();
  filter->add_option("--c", f.outlier_weight, "c of the score w = 1 + sum [c + (1 - c) exp(-d2 l / 2)]")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  filter->add_option("--d2", f.d2, "d2 of the score: scale of the Mahalanobis distance l")
      ->check(positiveNumber())
      ->capture_default_str();
  filter->add_option("--resample-threshold", f.resample_threshold,
                     "Resample when the effective sample size falls below this fraction of N")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  filter->add_option("--min-cell-points", f.min_points_per_cell, "Points a scan voxel needs for a Gaussian")
      ->check(CLI::Range(3u, 1000000u))
      ->capture_default_str();
  filter->add_option("--min-range", f.min_range_m, "Scan points closer to the sensor are dropped (m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  filter->add_option("--max-range", f.max_range_m, "Scan points farther from the sensor are dropped (m)")
      ->check(positiveNumber())
      ->capture_default_str();

  CLI::App* motion = app.add_option_group(
      "Motion model", "Noise of the prediction, one std per step: proportional to the increment plus a floor");
  motion->add_option("--motion-xy-per-m", m.xy_per_m, "x and y noise per metre travelled (m/m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  motion->add_option("--motion-xy-per-rad", m.xy_per_rad, "x and y noise per radian turned (m/rad)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  motion->add_option("--motion-xy-floor", m.xy_floor_m, "x and y noise added every step (m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  motion->add_option("--motion-yaw-per-rad", m.yaw_per_rad, "yaw noise per radian turned (rad/rad)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  motion->add_option("--motion-yaw-per-m", m.yaw_per_m, "yaw noise per metre travelled (rad/m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  motion->add_option("--motion-yaw-floor", m.yaw_floor_rad, "yaw noise added every step (rad)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();

  app.footer(
      "The ATE compares the estimate with the sequence's own poses, scan by scan, on the 2D translation: "
      "RMSE unaligned (as Saarinen et al. 2013 report NDT-MCL) and after the rigid alignment of Sturm et "
      "al. (rotation + translation, no scale), mean, median, max, and the scans lost (error above "
      "--lost-threshold). The filter's state is x, y, yaw; z, roll and pitch come from the odometry. "
      "Progress goes to stderr, the summary to stdout.\n"
      "Examples:\n"
      "  cndt sim --preset lifelong -o sim && cndt map sim/sequences/00 -o map00.ot\n"
      "  cndt localize --map map00.ot sim/sequences/01 -o traj01.txt --particles 250\n"
      "  cndt localize --map map00.ot sim/sequences/01 -o traj01.txt --odometry odom01.txt");
  return [a] { return runLocalize(*a); };
}

[[maybe_unused]] const bool registered = registerCommand(
    {"localize", "Localize a sequence in a map with NDT-MCL and score it by ATE", 35, &setupLocalize});

}  // namespace
}  // namespace cndt::cli
