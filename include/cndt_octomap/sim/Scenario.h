#pragma once
// Scenarios: a generated world, the routes an ego vehicle drives through it
// (one traversal per SemanticKITTI sequence) and the LiDAR that records them.
//
// Presets (scenarioPresets()):
//   tiny          a short street, one parked and one moving car, 16 x 360 beams: unit tests
//   high-dynamic  a four-lane street in dense traffic, pedestrians, cyclists (like KITTI 01/04)
//   low-dynamic   a two-lane street lined with parked cars, a few moving objects
//   lifelong      a boulevard with median parking, driven twice (sequences 00, 01): between
//                 them parked cars leave and arrive; one that leaves is hidden from the
//                 second route behind a truck that stays (the first route sees it from
//                 its open side on the way back)
//   parking-lot   tight rows of parked cars driven past twice; in 01 one car of a row is gone
//
// All traversals of a scenario share one world frame (z up, metres), so a
// map built from one sequence can be updated with the next. SemanticKITTI's
// own sequences start at the identity pose; these do not.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cndt_octomap/sim/Lidar.h"
#include "cndt_octomap/sim/PoseError.h"
#include "cndt_octomap/sim/Scene.h"
#include "cndt_octomap/sim/Trajectory.h"

namespace cndt::sim {

/// KITTI's calib.txt content: camera projections and the LiDAR-to-camera
/// transform (camera frame: z forward, x right, y down).
struct CameraCalibration {
  Eigen::Matrix4d T_cam_velo = Eigen::Matrix4d::Identity();  ///< KITTI's "Tr"
  std::array<Eigen::Matrix<double, 3, 4>, 4> P{};             ///< P0..P3
};
/// A realistic non-identity calibration of a KITTI-like rig.
CameraCalibration defaultCalibration();

struct Traversal {
  std::string sequence;  ///< "00", "01", ...
  Trajectory ego;        ///< ego vehicle's ground point, time from the traversal's start
  size_t scans = 0;      ///< scan k is taken at t = k / lidar.rate_hz
};

struct Scenario {
  std::string preset;
  uint64_t seed = 0;
  Scene scene;
  std::vector<Traversal> traversals;
  LidarSettings lidar;
  CameraCalibration calibration = defaultCalibration();
  /// The error of the poses written out (none: the true ones). Scans are
  /// always taken from the true poses.
  PoseErrorSettings pose_error;
};

std::vector<std::string> scenarioPresets();

/// Generates a preset. scans_per_traversal = 0 takes the preset's default;
/// otherwise the route (and the street around it) grows or shrinks to that
/// many scans. The result depends on (preset, seed, scans) only.
/// Throws std::invalid_argument for an unknown preset, naming the valid ones.
Scenario makeScenario(const std::string& preset, uint64_t seed, size_t scans_per_traversal = 0);

/// Time stamp of scan `scan` within its traversal (s).
double scanTime(const Scenario& scenario, size_t scan);
/// T_world_sensor of the LiDAR at time t (s) of `traversal`.
Eigen::Isometry3d sensorPoseAt(const Scenario& scenario, size_t traversal, double time_s);

/// T_world_sensor of every scan of `traversal`, as the sensor truly was.
std::vector<Eigen::Isometry3d> groundTruthSensorPoses(const Scenario& scenario, size_t traversal);
/// The poses a user is given for `traversal`: groundTruthSensorPoses with
/// scenario.pose_error applied, from a stream of the scenario's seed that
/// nothing else draws from (the scene and the scans stay the same).
std::vector<Eigen::Isometry3d> reportedSensorPoses(const Scenario& scenario, size_t traversal);

/// One sweep of `traversal` at scan index `scan`: points in the sensor frame,
/// labels, and the sensor pose at the scan's time stamp. Deterministic; any
/// scan can be simulated on its own, in any order.
SimulatedScan simulateScan(const Scenario& scenario, size_t traversal, size_t scan);
/// The same into `out`, reusing its buffers (faster in a loop over scans).
void simulateScan(const Scenario& scenario, size_t traversal, size_t scan, SimulatedScan& out);

/// Writes out_dir/sequences/NN/{velodyne/*.bin, labels/*.label, poses.txt,
/// calib.txt, times.txt, objects.csv, boxes.csv} for every traversal, every
/// file crash-safe (cndt::writeFileAtomically). poses.txt holds the reported
/// poses; with a pose error, poses_groundtruth.txt holds the true ones (the
/// scans, in the sensor frame, are the same either way; objects.csv and
/// boxes.csv are in the true world frame). `progress(done, total)` is
/// called after each scan. Throws cndt::FileError.
void writeScenario(const Scenario& scenario, const std::string& out_dir,
                   const std::function<void(size_t done, size_t total)>& progress = {});

/// "sequences/NN" folder of a traversal below out_dir.
std::string sequenceDirectory(const std::string& out_dir, const Scenario& scenario, size_t traversal);

}  // namespace cndt::sim
