#include "cndt_octomap/localization/Pose2.h"

#include <cmath>

namespace cndt::localization {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double wrapAngle(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * kPi);  // [-pi, pi]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrapAngle(a.yaw + b.yaw)};
}

Pose2 between(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrapAngle(b.yaw - a.yaw)};
}

Pose2 planarPart(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d& R = T.linear();
  return {T.translation().x(), T.translation().y(), std::atan2(R(1, 0), R(0, 0))};
}

Attitude attitudeOf(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d& R = T.linear();
  Attitude a;
  a.z = T.translation().z();
  a.pitch = std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2)));
  a.roll = std::atan2(R(2, 1), R(2, 2));
  return a;
}

Eigen::Isometry3d toIsometry(const Pose2& p, const Attitude& a) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(a.pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(a.roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.x, p.y, a.z);
  return T;
}

}  // namespace cndt::localization
