// The LiDAR model: beam geometry, noise, dropouts, labels, rolling shutter.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "SimTestSupport.h"
#include "cndt_octomap/SemanticKittiLabels.h"
#include "cndt_octomap/sim/Lidar.h"
#include "cndt_octomap/sim/Scenario.h"

namespace cndt::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

TEST(SimLidar, DefaultsModelTheHdl64e) {
  const LidarSettings s;
  EXPECT_EQ(s.beams, 64);
  EXPECT_EQ(s.azimuth_steps, 2000);
  EXPECT_DOUBLE_EQ(s.rate_hz, 10.0);
  EXPECT_DOUBLE_EQ(s.max_range_m, 120.0);
  EXPECT_DOUBLE_EQ(s.mount_height_m, 1.73);
  EXPECT_FALSE(s.rolling_shutter);
  const LidarSweep sweep(s);
  // Beams evenly from +2.0 to -24.8 degrees, top first.
  for (size_t b = 0; b < 64; ++b) {
    const double el = std::asin(sweep.beamDirection(b, 0).z());
    EXPECT_NEAR(el, (2.0 - 26.8 * static_cast<double>(b) / 63.0) * kDeg, 1e-12);
  }
  // The sweep starts behind, faces forward half-way (the scan's time stamp)
  // and turns clockwise seen from above: left comes after back and before front.
  EXPECT_LT(sweep.beamDirection(0, 0).x(), -0.99);
  EXPECT_GT(sweep.beamDirection(0, 1000).x(), 0.99);
  EXPECT_GT(sweep.beamDirection(0, 500).y(), 0.99);
  EXPECT_LT(sweep.beamDirection(0, 1500).y(), -0.99);
  EXPECT_NEAR(sweep.columnTimeOffset(0), -0.05, 1e-4);
  EXPECT_NEAR(sweep.columnTimeOffset(1999), 0.05, 1e-4);
}

/// Every point lies on (within noise of) the surface that its label names,
/// and every label names something that is in the scene at that time.
void expectPointsOnLabelledSurfaces(const Scenario& sc, size_t traversal, size_t scan, double tolerance) {
  const SimulatedScan s = simulateScan(sc, traversal, scan);
  const SceneSnapshot scene = snapshotAt(sc.scene, traversal, s.time_s);
  ASSERT_EQ(s.points.size(), s.labels.size());
  ASSERT_GT(s.points.size(), 1000u);
  std::set<uint32_t> labels_in_scene;
  for (const auto& shape : scene.shapes()) labels_in_scene.insert(shape.label);
  size_t things = 0;
  for (size_t i = 0; i < s.points.size(); ++i) {
    const uint32_t label = s.labels[i];
    ASSERT_NE(findSemanticLabel(labelClass(label)), nullptr) << label;
    if (labelInstance(label) != 0) {
      ++things;
      const SceneObject* object = sc.scene.findInstance(labelInstance(label));
      ASSERT_NE(object, nullptr);
      EXPECT_EQ(object->class_id, labelClass(label));
      ASSERT_TRUE(object->poseAt(traversal, s.time_s)) << "points of an absent object";
    }
    const double d = test::distanceToLabelledSurface(scene, test::worldPoint(s, i), label);
    ASSERT_LT(d, tolerance) << "point " << i << " labelled " << labelClass(label) << "/" << labelInstance(label);
  }
  EXPECT_GT(things, 0u);
}

TEST(SimLidar, PointsLieOnTheSurfaceTheirLabelNames) {
  Scenario sc = makeScenario("tiny", 3);
  // Range noise (sd 0.02 m) moves points along the beam: never further than
  // that from the surface; 6 sd over some ten thousand points.
  expectPointsOnLabelledSurfaces(sc, 0, 0, 0.12);
  expectPointsOnLabelledSurfaces(sc, 0, 7, 0.12);
  sc.lidar.range_noise_sd_m = 0.0;
  expectPointsOnLabelledSurfaces(sc, 0, 4, 2e-3);
}

TEST(SimLidar, PointsLieOnTheirSurfacesInDenseTraffic) {
  Scenario sc = makeScenario("high-dynamic", 5, 20);
  sc.lidar.azimuth_steps = 500;
  sc.lidar.range_noise_sd_m = 0.0;
  expectPointsOnLabelledSurfaces(sc, 0, 10, 2e-3);
}

TEST(SimLidar, RangesRespectTheLimitsAndIntensitiesAreUnit) {
  Scenario sc = makeScenario("tiny", 3);
  sc.lidar.beams = 64;
  sc.lidar.azimuth_steps = 2000;
  const SimulatedScan s = simulateScan(sc, 0, 2);
  EXPECT_GT(s.points.size(), 60000u);
  for (const auto& p : s.points) {
    const double r = p.head<3>().norm();
    ASSERT_GE(r, sc.lidar.min_range_m);
    ASSERT_LE(r, sc.lidar.max_range_m + 1e-3);
    ASSERT_GE(p.w(), 0.0f);
    ASSERT_LE(p.w(), 1.0f);
  }
}

/// A sensor at the origin inside a walled yard, so that every ray returns.
Scenario walledYard() {
  Scenario sc;
  sc.scene.ground = GroundProfile();
  for (int side = 0; side < 4; ++side) {
    SceneObject wall;
    wall.class_id = 50;
    Shape s;
    s.half_size = {30.0, 0.5, 10.0};
    s.centre = {0.0, 0.0, 10.0};
    wall.shapes.push_back(s);
    const double a = side * 0.5 * kPi;
    wall.pose = {25.0 * std::cos(a), 25.0 * std::sin(a), a + 0.5 * kPi};
    sc.scene.objects.push_back(wall);
  }
  Traversal t;
  t.sequence = "00";
  t.scans = 5;
  t.ego = Trajectory::constantSpeed({{-5.0, 0.0}, {5.0, 0.0}}, 10.0);
  sc.traversals.push_back(t);
  sc.lidar.beams = 16;
  sc.lidar.azimuth_steps = 360;
  sc.lidar.dropout_probability = 0.0;
  sc.lidar.range_noise_sd_m = 0.0;
  return sc;
}

TEST(SimLidar, RangeNoiseAndDropoutsHaveTheirSetStatistics) {
  Scenario sc = walledYard();
  sc.lidar.beams = 64;
  sc.lidar.azimuth_steps = 2000;
  const SimulatedScan exact = simulateScan(sc, 0, 2);
  ASSERT_EQ(exact.points.size(), 64u * 2000u);  // every ray returns
  sc.lidar.range_noise_sd_m = 0.02;
  const SimulatedScan noisy = simulateScan(sc, 0, 2);
  ASSERT_EQ(noisy.points.size(), exact.points.size());
  double sum = 0.0, sum2 = 0.0;
  for (size_t i = 0; i < exact.points.size(); ++i) {
    const double e = noisy.points[i].head<3>().norm() - exact.points[i].head<3>().norm();
    sum += e;
    sum2 += e * e;
  }
  const double n = static_cast<double>(exact.points.size());
  EXPECT_NEAR(sum / n, 0.0, 5e-4);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 1e-3);

  sc.lidar.dropout_probability = 0.02;
  const SimulatedScan dropped = simulateScan(sc, 0, 2);
  EXPECT_NEAR(1.0 - static_cast<double>(dropped.points.size()) / n, 0.02, 0.003);
}

TEST(SimLidar, RollingShutterFiresEachColumnFromItsOwnPose) {
  Scenario sc = walledYard();
  const SimulatedScan still = simulateScan(sc, 0, 2);
  sc.lidar.rolling_shutter = true;
  const SimulatedScan rolling = simulateScan(sc, 0, 2);
  const size_t cols = 360, beams = 16;
  ASSERT_EQ(rolling.points.size(), cols * beams);
  EXPECT_TRUE(rolling.T_world_sensor.isApprox(still.T_world_sensor));
  const LidarSweep sweep(sc.lidar);
  const SceneSnapshot scene = snapshotAt(sc.scene, 0, rolling.time_s);
  double worst_own = 0.0, worst_stamp = 0.0;
  for (size_t b = 0; b < beams; ++b)
    for (size_t c = 0; c < cols; ++c) {
      const size_t i = b * cols + c;
      const Eigen::Vector3d p = rolling.points[i].head<3>().cast<double>();
      const Eigen::Isometry3d T_fire = sensorPoseAt(sc, 0, rolling.time_s + sweep.columnTimeOffset(c));
      worst_own = std::max(worst_own, test::distanceToLabelledSurface(scene, T_fire * p, rolling.labels[i]));
      worst_stamp = std::max(worst_stamp, test::distanceToLabelledSurface(scene, rolling.T_world_sensor * p, rolling.labels[i]));
    }
  // In the frame of its own firing pose every point is on its surface; in the
  // scan's stamped frame the first and last columns are off by up to half a
  // sweep of motion (10 m/s * 0.05 s).
  EXPECT_LT(worst_own, 1e-3);
  EXPECT_GT(worst_stamp, 0.3);
}

}  // namespace
}  // namespace cndt::sim
