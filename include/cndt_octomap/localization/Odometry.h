#pragma once
// Simulated odometry (an INS or wheel odometry) from ground-truth poses: the
// planar increments between consecutive poses get noise proportional to
// them, and the noisy increments are chained, so the odometry drifts from
// the truth as real odometry does. z, roll and pitch are passed through
// from the truth (a gravity-referenced INS measures roll and pitch
// absolutely; the filter takes z as a change of height only).

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

#include "cndt_octomap/localization/Pose2.h"

namespace cndt::localization {

/// One standard deviation of the error of each increment.
struct OdometryNoise {
  double translation_per_m = 0.05;  ///< m of x and y error per m travelled
  double yaw_per_rad = 0.05;        ///< rad of yaw error per rad turned
  double yaw_per_m = 0.001;         ///< rad of yaw error per m travelled (gyro drift)
};

/// The same, one pose at a time (a sequence need not be held in memory):
/// next(truth_k) returns odometry pose k; pose 0 is truth_0.
class OdometrySimulator {
 public:
  /// Throws std::invalid_argument for a negative or non-finite noise.
  OdometrySimulator(const OdometryNoise& noise, uint64_t seed);
  Eigen::Isometry3d next(const Eigen::Isometry3d& T_world_sensor);

 private:
  double standardNormal();

  OdometryNoise noise_;
  std::mt19937_64 rng_;
  bool started_ = false;
  Pose2 last_truth_;
  Pose2 odometry_;
};

/// Odometry poses T_odom_sensor, one per ground-truth pose, starting at
/// truth[0] (OdometrySimulator over all of them). The same (truth, noise, seed) gives the same poses on every
/// platform.
std::vector<Eigen::Isometry3d> simulateOdometry(const std::vector<Eigen::Isometry3d>& T_world_sensor,
                                                const OdometryNoise& noise, uint64_t seed);

}  // namespace cndt::localization
