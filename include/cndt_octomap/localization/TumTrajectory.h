#pragma once
// Trajectories in the TUM RGB-D benchmark's text format, one pose a line:
//   timestamp tx ty tz qx qy qz qw
// (seconds, metres, unit quaternion of the rotation from the pose's frame
// to the world frame). Lines that are empty or start with '#' are comments.

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace cndt::localization {

struct StampedPose {
  double time_s = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/// Throws cndt::InputError naming the file (and the line) when it is
/// missing, unreadable, or a line does not hold 8 finite numbers with a
/// non-zero quaternion (quaternions are normalised).
std::vector<StampedPose> readTumTrajectory(const std::string& path);

/// Writes crash-safely (temporary file + rename); throws cndt::FileError.
/// `header`, if given, is written first as '#' comment lines.
void writeTumTrajectory(const std::string& path, const std::vector<StampedPose>& poses,
                        const std::string& header = "");

}  // namespace cndt::localization
