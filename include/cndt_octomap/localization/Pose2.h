#pragma once
// Planar poses: the state of the localization filter (x, y, yaw), and the
// split of a 3D pose into that state and the parts that come from odometry
// (z, roll, pitch).
//
// Rotations follow the z-y-x convention R = Rz(yaw) Ry(pitch) Rx(roll). A
// rotation of the world about z changes only the yaw, so roll and pitch of
// a gravity-aligned odometry frame can be used in the map frame as they are.

#include <Eigen/Geometry>

namespace cndt::localization {

/// A pose in the plane: position x, y (m), heading yaw (rad, about z).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// a (+) b: b expressed in a's frame, moved to a's parent frame.
Pose2 compose(const Pose2& a, const Pose2& b);
/// a^-1 (+) b: b expressed in a's frame (the increment from a to b).
Pose2 between(const Pose2& a, const Pose2& b);
/// The angle in (-pi, pi].
double wrapAngle(double angle_rad);

/// The parts of a 3D pose the filter does not estimate.
struct Attitude {
  double z = 0.0;      ///< height (m)
  double roll = 0.0;   ///< rad
  double pitch = 0.0;  ///< rad
};

/// x, y and yaw of a 3D pose.
Pose2 planarPart(const Eigen::Isometry3d& T);
/// z, roll and pitch of a 3D pose.
Attitude attitudeOf(const Eigen::Isometry3d& T);
/// The 3D pose with planar part `p` and attitude `a`.
Eigen::Isometry3d toIsometry(const Pose2& p, const Attitude& a);

}  // namespace cndt::localization
