#pragma once
// Motion on the ground plane: a polyline driven or walked at a speed that is
// constant on each segment. Moving objects and the ego vehicle use it; the
// heading is the direction of the current segment (arcs are drawn as dense
// polylines, so headings change in small steps).

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace cndt::sim {

/// A position and heading on the ground (world frame, m and rad about z).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

class Trajectory {
 public:
  Trajectory() = default;
  /// `waypoints` (at least 2, consecutive ones distinct) and one speed per
  /// segment (m/s, > 0); the object is at waypoints[0] at `start_time_s`.
  /// Throws std::invalid_argument otherwise.
  Trajectory(std::vector<Eigen::Vector2d> waypoints, std::vector<double> speeds_mps,
             double start_time_s = 0.0);
  /// The same speed on every segment.
  static Trajectory constantSpeed(std::vector<Eigen::Vector2d> waypoints, double speed_mps,
                                  double start_time_s = 0.0);

  /// Pose at time t (s); nullopt before the start or after the end (the
  /// object is not in the scene then).
  std::optional<Pose2> poseAt(double t) const;
  /// Pose at time t, held at the first/last pose outside the time span.
  Pose2 clampedPoseAt(double t) const;

  double startTime() const { return times_.empty() ? 0.0 : times_.front(); }
  double endTime() const { return times_.empty() ? 0.0 : times_.back(); }
  double length() const;
  bool empty() const { return waypoints_.empty(); }
  const std::vector<Eigen::Vector2d>& waypoints() const { return waypoints_; }
  const std::vector<double>& speeds() const { return speeds_; }

 private:
  Pose2 poseOnSegment(size_t segment, double t) const;

  std::vector<Eigen::Vector2d> waypoints_;
  std::vector<double> speeds_;  ///< m/s per segment
  std::vector<double> times_;   ///< s at each waypoint
};

/// Appends to `points` an arc of a circle (centre, radius) from angle a0 to
/// a1 (rad, counter-clockwise positive), in steps no longer than step_m,
/// leaving out the arc's first point.
void appendArc(std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& centre, double radius,
               double a0, double a1, double step_m = 0.5);

}  // namespace cndt::sim
