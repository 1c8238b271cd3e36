#include "cndt_octomap/localization/Odometry.h"

#include <cmath>
#include <stdexcept>

namespace cndt::localization {

OdometrySimulator::OdometrySimulator(const OdometryNoise& noise, uint64_t seed) : noise_(noise), rng_(seed) {
  for (double v : {noise.translation_per_m, noise.yaw_per_rad, noise.yaw_per_m})
    if (!(v >= 0.0 && std::isfinite(v)))
      throw std::invalid_argument("OdometryNoise: every standard deviation must be finite and >= 0");
}

double OdometrySimulator::standardNormal() {
  // Box-Muller from 53-bit uniforms: the same numbers with every standard library.
  const double u1 = 1.0 - static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  const double u2 = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

Eigen::Isometry3d OdometrySimulator::next(const Eigen::Isometry3d& T_world_sensor) {
  const Pose2 truth = planarPart(T_world_sensor);
  if (!started_) {
    started_ = true;
    last_truth_ = odometry_ = truth;
    return T_world_sensor;
  }
  Pose2 increment = between(last_truth_, truth);
  last_truth_ = truth;
  const double travelled = std::hypot(increment.x, increment.y);
  const double sd_xy = noise_.translation_per_m * travelled;
  const double sd_yaw = noise_.yaw_per_rad * std::abs(increment.yaw) + noise_.yaw_per_m * travelled;
  increment.x += sd_xy * standardNormal();
  increment.y += sd_xy * standardNormal();
  increment.yaw += sd_yaw * standardNormal();
  odometry_ = compose(odometry_, increment);
  return toIsometry(odometry_, attitudeOf(T_world_sensor));
}

std::vector<Eigen::Isometry3d> simulateOdometry(const std::vector<Eigen::Isometry3d>& T_world_sensor,
                                                const OdometryNoise& noise, uint64_t seed) {
  OdometrySimulator simulator(noise, seed);
  std::vector<Eigen::Isometry3d> odometry;
  odometry.reserve(T_world_sensor.size());
  for (const Eigen::Isometry3d& T : T_world_sensor) odometry.push_back(simulator.next(T));
  return odometry;
}

}  // namespace cndt::localization
