#include "cndt_octomap/sim/Trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cndt::sim {

Trajectory::Trajectory(std::vector<Eigen::Vector2d> waypoints, std::vector<double> speeds_mps,
                       double start_time_s)
    : waypoints_(std::move(waypoints)), speeds_(std::move(speeds_mps)) {
  if (waypoints_.size() < 2) throw std::invalid_argument("trajectory needs at least two waypoints");
  if (speeds_.size() != waypoints_.size() - 1)
    throw std::invalid_argument("trajectory needs one speed per segment");
  times_.reserve(waypoints_.size());
  times_.push_back(start_time_s);
  for (size_t i = 0; i + 1 < waypoints_.size(); ++i) {
    const double len = (waypoints_[i + 1] - waypoints_[i]).norm();
    if (!(len > 0.0)) throw std::invalid_argument("trajectory waypoints must be distinct");
    if (!(speeds_[i] > 0.0) || !std::isfinite(speeds_[i]))
      throw std::invalid_argument("trajectory speeds must be positive");
    times_.push_back(times_.back() + len / speeds_[i]);
  }
}

Trajectory Trajectory::constantSpeed(std::vector<Eigen::Vector2d> waypoints, double speed_mps,
                                     double start_time_s) {
  const size_t segments = waypoints.empty() ? 0 : waypoints.size() - 1;
  return Trajectory(std::move(waypoints), std::vector<double>(segments, speed_mps), start_time_s);
}

Pose2 Trajectory::poseOnSegment(size_t i, double t) const {
  const Eigen::Vector2d& a = waypoints_[i];
  const Eigen::Vector2d& b = waypoints_[i + 1];
  const double f = std::clamp((t - times_[i]) / (times_[i + 1] - times_[i]), 0.0, 1.0);
  const Eigen::Vector2d p = a + f * (b - a);
  return {p.x(), p.y(), std::atan2(b.y() - a.y(), b.x() - a.x())};
}

std::optional<Pose2> Trajectory::poseAt(double t) const {
  if (times_.empty() || t < times_.front() || t > times_.back()) return std::nullopt;
  return clampedPoseAt(t);
}

Pose2 Trajectory::clampedPoseAt(double t) const {
  if (times_.empty()) return {};
  // The segment whose time span holds t (the last one for t past the end).
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  size_t seg = it == times_.begin() ? 0 : static_cast<size_t>(it - times_.begin()) - 1;
  seg = std::min(seg, waypoints_.size() - 2);
  return poseOnSegment(seg, t);
}

double Trajectory::length() const {
  double len = 0.0;
  for (size_t i = 0; i + 1 < waypoints_.size(); ++i) len += (waypoints_[i + 1] - waypoints_[i]).norm();
  return len;
}

void appendArc(std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& centre, double radius, double a0,
               double a1, double step_m) {
  const double sweep = a1 - a0;
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) * radius / step_m)));
  for (int i = 1; i <= steps; ++i) {
    const double a = a0 + sweep * i / steps;
    points.emplace_back(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a));
  }
}

}  // namespace cndt::sim
