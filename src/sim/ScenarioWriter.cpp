// Writes a scenario as SemanticKITTI sequences with ground truth.
#include <cstdio>
#include <filesystem>
#include <regex>

#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/KittiFormat.h"
#include "cndt_octomap/sim/GroundTruth.h"
#include "cndt_octomap/sim/Scenario.h"

namespace cndt::sim {
namespace {

namespace fs = std::filesystem;

void makeDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw FileError(dir.string(), "cannot create directory: " + ec.message());
}

/// Frames left over from an earlier, longer run into the same folder would
/// not match poses.txt any more: remove NNNNNN.<extension> from `count` on.
void removeStaleFrames(const fs::path& dir, const std::string& extension, size_t count) {
  const std::regex frame("([0-9]{6})\\." + extension);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, m, frame) && std::stoul(m[1].str()) >= count) {
      fs::remove(entry.path(), ec);
      if (ec) throw FileError(entry.path().string(), "cannot remove a stale frame: " + ec.message());
    }
  }
}

io::KittiCalib kittiCalib(const CameraCalibration& c) {
  io::KittiCalib k;
  k.Tr = c.T_cam_velo;
  k.P.assign(c.P.begin(), c.P.end());
  return k;
}

void writeTimes(const std::string& path, size_t scans, const Scenario& scenario) {
  writeFileAtomically(path, [&](std::ostream& os) {
    char buf[32];
    for (size_t k = 0; k < scans; ++k) {
      std::snprintf(buf, sizeof buf, "%e\n", scanTime(scenario, k));
      os << buf;
    }
  });
}

void writeScenarioSummary(const std::string& path, const Scenario& s) {
  writeFileAtomically(path, [&](std::ostream& os) {
    os << "# cndt_octomap simulated scenario; all sequences share one world frame\n"
       << "preset: " << s.preset << '\n'
       << "seed: " << s.seed << '\n';
    for (const auto& t : s.traversals) os << "sequence " << t.sequence << ": " << t.scans << " scans\n";
    os << "lidar: " << s.lidar.beams << " beams x " << s.lidar.azimuth_steps << " columns, " << s.lidar.rate_hz
       << " Hz, range " << s.lidar.min_range_m << "-" << s.lidar.max_range_m << " m, noise "
       << s.lidar.range_noise_sd_m << " m, dropout " << s.lidar.dropout_probability << ", rolling shutter "
       << (s.lidar.rolling_shutter ? "on" : "off") << '\n';
    // Only when there is one, so that summaries without a pose error stay as
    // they were.
    if (s.pose_error.kind != PoseErrorKind::None)
      os << "pose error: " << describePoseError(s.pose_error)
         << " (poses.txt reported, poses_groundtruth.txt true)\n";
  });
}

}  // namespace

void writeScenario(const Scenario& scenario, const std::string& out_dir,
                   const std::function<void(size_t done, size_t total)>& progress) {
  size_t total = 0;
  for (const auto& t : scenario.traversals) total += t.scans;
  size_t done = 0;
  const io::KittiCalib calib = kittiCalib(scenario.calibration);
  makeDirectory(out_dir);
  writeScenarioSummary(out_dir + "/scenario.txt", scenario);

  for (size_t k = 0; k < scenario.traversals.size(); ++k) {
    const Traversal& traversal = scenario.traversals[k];
    const fs::path dir = sequenceDirectory(out_dir, scenario, k);
    makeDirectory(dir / "velodyne");
    makeDirectory(dir / "labels");
    removeStaleFrames(dir / "velodyne", "bin", traversal.scans);
    removeStaleFrames(dir / "labels", "label", traversal.scans);

    // KITTI stores camera poses: P_k = Tr * T_world_lidar_k * inverse(Tr).
    // Here they are not relative to the first frame but to the scenario's
    // shared world frame, so the traversals of one scenario line up.
    // The scans are in the sensor frame, so a pose error changes poses.txt
    // and nothing else.
    const std::vector<Eigen::Isometry3d> reported = reportedSensorPoses(scenario, k);
    std::vector<Eigen::Matrix4d> poses, true_poses;
    poses.reserve(traversal.scans);
    true_poses.reserve(traversal.scans);
    SimulatedScan scan;
    for (size_t s = 0; s < traversal.scans; ++s) {
      simulateScan(scenario, k, s, scan);
      const std::string name = io::kittiFrameName(s);
      io::writeKittiBin((dir / "velodyne" / (name + ".bin")).string(), scan.points);
      io::writeKittiLabels((dir / "labels" / (name + ".label")).string(), scan.labels);
      poses.push_back(io::cameraPoseFromLidarPose(reported[s].matrix(), calib.Tr));
      true_poses.push_back(io::cameraPoseFromLidarPose(scan.T_world_sensor.matrix(), calib.Tr));
      if (progress) progress(++done, total);
    }
    io::writeKittiPoses((dir / "poses.txt").string(), poses);
    const fs::path truth_path = dir / "poses_groundtruth.txt";
    if (scenario.pose_error.kind != PoseErrorKind::None) {
      io::writeKittiPoses(truth_path.string(), true_poses);
    } else {
      // One left from an earlier run with a pose error would claim these
      // poses.txt were wrong.
      std::error_code ec;
      fs::remove(truth_path, ec);
      if (ec) throw FileError(truth_path.string(), "cannot remove a stale file: " + ec.message());
    }
    io::writeKittiCalib((dir / "calib.txt").string(), calib);
    writeTimes((dir / "times.txt").string(), traversal.scans, scenario);
    writeGroundTruth(groundTruth(scenario, k), dir.string());
  }
}

}  // namespace cndt::sim
