// Trajectories: positions, headings and presence over time.
#include <gtest/gtest.h>

#include <cmath>

#include "cndt_octomap/sim/Trajectory.h"

namespace cndt::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(SimTrajectory, ConstantSpeedAlongALine) {
  const Trajectory t = Trajectory::constantSpeed({{0, 0}, {100, 0}}, 10.0, 2.0);
  EXPECT_DOUBLE_EQ(t.startTime(), 2.0);
  EXPECT_DOUBLE_EQ(t.endTime(), 12.0);
  EXPECT_DOUBLE_EQ(t.length(), 100.0);
  const auto p = t.poseAt(4.5);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 25.0, 1e-12);
  EXPECT_NEAR(p->y, 0.0, 1e-12);
  EXPECT_NEAR(p->yaw, 0.0, 1e-12);
  // Absent outside its time span; clampedPoseAt holds the ends.
  EXPECT_FALSE(t.poseAt(1.9));
  EXPECT_FALSE(t.poseAt(12.1));
  EXPECT_NEAR(t.clampedPoseAt(0.0).x, 0.0, 1e-12);
  EXPECT_NEAR(t.clampedPoseAt(20.0).x, 100.0, 1e-12);
}

TEST(SimTrajectory, PiecewiseConstantSpeedAndHeading) {
  // 10 m east at 5 m/s (2 s), then 10 m north at 2 m/s (5 s).
  const Trajectory t({{0, 0}, {10, 0}, {10, 10}}, {5.0, 2.0});
  EXPECT_DOUBLE_EQ(t.endTime(), 7.0);
  auto p = t.poseAt(1.0);
  EXPECT_NEAR(p->x, 5.0, 1e-12);
  EXPECT_NEAR(p->yaw, 0.0, 1e-12);
  p = t.poseAt(4.5);
  EXPECT_NEAR(p->x, 10.0, 1e-12);
  EXPECT_NEAR(p->y, 5.0, 1e-12);
  EXPECT_NEAR(p->yaw, 0.5 * kPi, 1e-12);
  // Heading backwards along -x.
  const Trajectory back = Trajectory::constantSpeed({{10, 3}, {0, 3}}, 1.0);
  EXPECT_NEAR(std::abs(back.poseAt(1.0)->yaw), kPi, 1e-12);
}

TEST(SimTrajectory, ArcsAreDenseCircles) {
  std::vector<Eigen::Vector2d> pts{{0, -4}};
  appendArc(pts, {0, 0}, 4.0, -0.5 * kPi, 0.5 * kPi, 0.5);
  EXPECT_GE(pts.size(), 26u);  // pi * 4 m in steps of at most 0.5 m
  for (const auto& p : pts) EXPECT_NEAR(p.norm(), 4.0, 1e-12);
  EXPECT_NEAR(pts.back().y(), 4.0, 1e-12);
  EXPECT_NEAR(pts[pts.size() / 2].x(), 4.0, 0.1);
}

TEST(SimTrajectory, RejectsBadInput) {
  EXPECT_THROW(Trajectory({{0, 0}}, {}), std::invalid_argument);
  EXPECT_THROW(Trajectory({{0, 0}, {1, 0}}, {}), std::invalid_argument);
  EXPECT_THROW(Trajectory({{0, 0}, {0, 0}}, {1.0}), std::invalid_argument);
  EXPECT_THROW(Trajectory({{0, 0}, {1, 0}}, {0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace cndt::sim
