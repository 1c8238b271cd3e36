#include "cndt_octomap/sim/Scenario.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "Presets.h"
#include "Random.h"

namespace cndt::sim {
namespace {

struct PresetEntry {
  const char* name;
  Scenario (*make)(uint64_t seed, size_t scans);
};
const PresetEntry kPresets[] = {
    {"tiny", makeTinyScenario},
    {"high-dynamic", makeHighDynamicScenario},
    {"low-dynamic", makeLowDynamicScenario},
    {"lifelong", makeLifelongScenario},
    {"parking-lot", makeParkingLotScenario},
};

}  // namespace

CameraCalibration defaultCalibration() {
  CameraCalibration c;
  // Camera axes from LiDAR axes (camera z forward, x right, y down), then
  // the small misalignment any real rig has.
  Eigen::Matrix3d axes;
  axes << 0, -1, 0,  //
      0, 0, -1,      //
      1, 0, 0;
  const Eigen::Matrix3d misalignment = (Eigen::AngleAxisd(0.0041, Eigen::Vector3d::UnitX()) *
                                        Eigen::AngleAxisd(-0.0063, Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(0.0029, Eigen::Vector3d::UnitZ()))
                                           .toRotationMatrix();
  const Eigen::Matrix3d R = misalignment * axes;
  // The left grey camera sits 0.27 m ahead of the LiDAR and 0.08 m below it.
  const Eigen::Vector3d camera_in_lidar(0.27, -0.01, -0.08);
  c.T_cam_velo.setIdentity();
  c.T_cam_velo.topLeftCorner<3, 3>() = R;
  c.T_cam_velo.topRightCorner<3, 1>() = -R * camera_in_lidar;

  // Rectified pinhole projections of a 1240 x 376 stereo rig: P0 the left
  // grey camera, P1 the right one 0.54 m to its right, P2/P3 the colour pair.
  const double f = 720.0, cx = 620.5, cy = 187.5;
  for (auto& P : c.P) {
    P.setZero();
    P(0, 0) = f;
    P(0, 2) = cx;
    P(1, 1) = f;
    P(1, 2) = cy;
    P(2, 2) = 1.0;
  }
  c.P[1](0, 3) = -f * 0.54;
  c.P[2](0, 3) = f * 0.06;
  c.P[2](1, 3) = 0.2;
  c.P[2](2, 3) = 0.003;
  c.P[3](0, 3) = -f * 0.47;
  c.P[3](1, 3) = 0.4;
  c.P[3](2, 3) = 0.003;
  return c;
}

std::vector<std::string> scenarioPresets() {
  std::vector<std::string> names;
  for (const auto& p : kPresets) names.emplace_back(p.name);
  return names;
}

Scenario makeScenario(const std::string& preset, uint64_t seed, size_t scans_per_traversal) {
  for (const auto& p : kPresets)
    if (preset == p.name) return p.make(seed, scans_per_traversal);
  std::string valid;
  for (const auto& p : kPresets) valid += (valid.empty() ? "" : ", ") + std::string(p.name);
  throw std::invalid_argument("unknown scenario preset '" + preset + "' (valid: " + valid + ")");
}

double scanTime(const Scenario& scenario, size_t scan) {
  return static_cast<double>(scan) / scenario.lidar.rate_hz;
}

Eigen::Isometry3d sensorPoseAt(const Scenario& scenario, size_t traversal, double time_s) {
  const Pose2 ego = scenario.traversals.at(traversal).ego.clampedPoseAt(time_s);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(ego.x, ego.y,
                                    scenario.scene.groundHeight(ego.x, ego.y) + scenario.lidar.mount_height_m);
  T.linear() = Eigen::AngleAxisd(ego.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

std::vector<Eigen::Isometry3d> groundTruthSensorPoses(const Scenario& scenario, size_t traversal) {
  const size_t scans = scenario.traversals.at(traversal).scans;
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(scans);
  for (size_t k = 0; k < scans; ++k) poses.push_back(sensorPoseAt(scenario, traversal, scanTime(scenario, k)));
  return poses;
}

std::vector<Eigen::Isometry3d> reportedSensorPoses(const Scenario& scenario, size_t traversal) {
  // A seed of its own per traversal; the scans' noise seeds are
  // mixSeed(mixSeed(seed, traversal + 1), scan) and never meet it.
  constexpr uint64_t kPoseErrorSalt = 0x5EED0F9053ull;
  return reportedSensorPoses(groundTruthSensorPoses(scenario, traversal), scenario.pose_error,
                             mixSeed(mixSeed(scenario.seed, kPoseErrorSalt), traversal));
}

void simulateScan(const Scenario& scenario, size_t traversal, size_t scan, SimulatedScan& out) {
  if (traversal >= scenario.traversals.size())
    throw std::out_of_range("scenario has no traversal " + std::to_string(traversal));
  if (scan >= scenario.traversals[traversal].scans)
    throw std::out_of_range("traversal " + std::to_string(traversal) + " has no scan " + std::to_string(scan));
  const double t = scanTime(scenario, scan);
  const uint64_t noise_seed = mixSeed(mixSeed(scenario.seed, traversal + 1), scan);
  const Eigen::Isometry3d T_world_sensor = sensorPoseAt(scenario, traversal, t);

  if (!scenario.lidar.rolling_shutter) {
    scanScene(snapshotAt(scenario.scene, traversal, t), T_world_sensor, scenario.lidar, noise_seed, out);
  } else {
    // Each column from the sensor pose at its own firing time; moving
    // objects re-placed once per slice of the sweep.
    LidarSweep sweep(scenario.lidar);
    sweep.begin(out, noise_seed);
    const size_t columns = sweep.columns();
    const size_t slices = static_cast<size_t>(std::max(1, scenario.lidar.rolling_shutter_slices));
    for (size_t s = 0; s < slices; ++s) {
      const size_t c0 = s * columns / slices, c1 = (s + 1) * columns / slices;
      if (c0 == c1) continue;
      const double slice_time = t + 0.5 * (sweep.columnTimeOffset(c0) + sweep.columnTimeOffset(c1 - 1));
      const SceneSnapshot scene = snapshotAt(scenario.scene, traversal, slice_time);
      for (size_t c = c0; c < c1; ++c)
        sweep.fireColumn(c, scene, sensorPoseAt(scenario, traversal, t + sweep.columnTimeOffset(c)));
    }
    sweep.finish();
  }
  out.T_world_sensor = T_world_sensor;
  out.time_s = t;
}

SimulatedScan simulateScan(const Scenario& scenario, size_t traversal, size_t scan) {
  SimulatedScan out;
  simulateScan(scenario, traversal, scan, out);
  return out;
}

std::string sequenceDirectory(const std::string& out_dir, const Scenario& scenario, size_t traversal) {
  return out_dir + "/sequences/" + scenario.traversals.at(traversal).sequence;
}

}  // namespace cndt::sim
