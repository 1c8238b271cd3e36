#pragma once
// The poses a user is given, not the poses the sensor had. Real sequences
// come with poses from odometry or SLAM, and a map that trusts them carves
// away walls seen far ahead when they are seen again close by, a little off.
// The simulator scans from the true poses (the sensor is where it truly is)
// and reports these instead.
//
//   none      the true poses
//   odometry  the integral of noisy relative motions: per-scan translation
//             noise, a scale error on travelled distance and a heading that
//             drifts as a random walk plus a bias. The error grows without
//             bound with the distance driven, as wheel or visual odometry's.
//   slam      a loop-closing SLAM's poses: scale and heading errors that vary
//             slowly with distance and stay bounded, whose effect on position
//             is pulled back toward zero over a bounding length, plus
//             per-scan jitter. Defaults give typically 0.3-2 m of error
//             over 100 m (0.9 m on average) and a few cm from one scan to
//             the next, as the visual-SLAM poses of a real KITTI raw drive
//             disagree with LiDAR registration (up to 2.3 m over 60 m).
//
// The first pose is always exact (a map starts at the first pose). The error
// depends on (poses, settings, seed) only, drawn from its own stream so that
// changing the error does not change the scene, and every step draws the same
// numbers whatever the settings, so changing one magnitude leaves the other
// error components as they were.

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace cndt::sim {

enum class PoseErrorKind { None, Slam, Odometry };

/// "none", "slam", "odometry".
const char* poseErrorKindName(PoseErrorKind kind);
/// Inverse of poseErrorKindName; throws std::invalid_argument naming the valid ones.
PoseErrorKind parsePoseErrorKind(const std::string& name);

/// Odometry: errors of each relative motion between consecutive scans,
/// integrated. Defaults: a good wheel or visual odometry, about 1 % of the
/// distance driven (KITTI's odometry leaderboard ranks visual odometry at
/// 0.5-2 % translation error).
struct OdometryErrorSettings {
  double along_sd_m = 0.02;             ///< per scan, along the motion (m)
  double across_sd_m = 0.01;            ///< per scan, lateral and vertical (m)
  double scale_error = 0.01;            ///< travelled distance reported (1 + this) times too long
  double yaw_random_walk_deg = 0.05;    ///< per scan, sd of the heading increment's error (deg)
  double yaw_bias_deg = 0.002;          ///< per scan, constant heading increment error (deg, ccw)
  double tilt_random_walk_deg = 0.01;   ///< per scan, sd of roll and pitch increment errors (deg)
};

/// SLAM: a slowly varying, bounded error (Ornstein-Uhlenbeck processes in
/// the distance driven) plus per-scan jitter. Defaults after a real stereo
/// visual-SLAM run on a KITTI raw drive, checked against LiDAR registration:
/// a path a few percent too short or long, under 0.1 deg and 3-8 cm of
/// disagreement between nearby scans, 1-2 m between scans far apart.
struct SlamErrorSettings {
  double scale_sd = 0.015;              ///< sd of the scale error on travelled distance (fraction), wrong from the start
  double heading_sd_deg = 0.3;          ///< stationary sd of the slowly varying heading error (deg)
  double tilt_sd_deg = 0.05;            ///< stationary sd of the roll and pitch errors (deg)
  double correlation_length_m = 50.0;   ///< distance over which scale and rotation errors stay alike (m)
  double drift_sd_m = 0.01;             ///< per scan, random walk of position on top of scale and heading (m)
  double bound_length_m = 100.0;        ///< position error pulled back toward zero over this distance (m)
  double jitter_sd_m = 0.02;            ///< per scan, white position noise along each axis (m)
  double jitter_deg = 0.02;             ///< per scan, white rotation noise about each axis (deg)
};

struct PoseErrorSettings {
  PoseErrorKind kind = PoseErrorKind::None;
  OdometryErrorSettings odometry;
  SlamErrorSettings slam;
  /// Multiplies every magnitude above (not the correlation or bounding
  /// lengths): 0 gives the true poses, 2 twice the error.
  double scale = 1.0;
};

/// The poses a user would be given for a sensor that truly was at
/// `ground_truth` (T_world_sensor per scan). Same size as the input; the
/// first pose is exact. Throws std::invalid_argument for negative magnitudes
/// or non-positive lengths.
std::vector<Eigen::Isometry3d> reportedSensorPoses(const std::vector<Eigen::Isometry3d>& ground_truth,
                                                   const PoseErrorSettings& settings, uint64_t seed);

/// One line: the kind and its magnitudes, for summaries.
std::string describePoseError(const PoseErrorSettings& settings);

}  // namespace cndt::sim
