// The final map's decision on each point: occupancy of its own cell, and
// optionally agreement with the cell's NDT Gaussian.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "EvalTestSupport.h"
#include "cndt_octomap/eval/PointClassification.h"

namespace cndt::test {
namespace {

TEST(PointClassification, OccupiedCellsKeepFreeAndUnknownRemove) {
  ClusteredNdtOcTree map(0.5);
  map.updateNode(octomap::point3d(10.1f, 0.1f, 0.1f), true);   // occupied
  map.updateNode(octomap::point3d(20.1f, 0.1f, 0.1f), false);  // free
  octomap::Pointcloud points;
  points.push_back(10.2f, 0.3f, 0.4f);
  points.push_back(20.2f, 0.2f, 0.2f);
  points.push_back(30.0f, 0.0f, 0.0f);  // unknown
  points.push_back(10.6f, 0.1f, 0.1f);  // the next cell: unknown
  EXPECT_EQ(eval::classifyPoints(map, points), (std::vector<uint8_t>{1, 0, 0, 0}));
  EXPECT_TRUE(eval::isPointKept(map, points[0]));
  EXPECT_FALSE(eval::isPointKept(map, points[2]));
}

// A flat patch of 200 points in one 0.6 m cell, seen from above, in ndt-om.
ClusteredNdtOcTree roadCell() {
  ClusteredNdtOcTree map(0.6);
  map.setUpdateMode(UpdateMode::NdtOm);
  NdtSensorModel model;
  model.min_range_m = 0.5;
  map.setSensorModel(model);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.1f, 0.5f);
  std::normal_distribution<float> noise(0.0f, 0.005f);
  octomap::Pointcloud scan;
  for (int i = 0; i < 200; ++i) scan.push_back(u(rng), u(rng), 0.3f + noise(rng));
  map.insertPointCloud(scan, octomap::point3d(0.3f, 0.3f, 8.0f));
  return map;
}

TEST(PointClassification, GaussianAgreementDropsPointsOffTheSurface) {
  const ClusteredNdtOcTree map = roadCell();
  const auto* node = map.search(octomap::point3d(0.3f, 0.3f, 0.3f));
  ASSERT_NE(node, nullptr);
  ASSERT_TRUE(map.isNodeOccupied(node));
  ASSERT_TRUE(node->hasGaussian());
  octomap::Pointcloud points;
  points.push_back(0.2f, 0.4f, 0.3f);   // on the surface
  points.push_back(0.3f, 0.3f, 0.5f);   // 0.2 m above it, same cell (a car's wheel)
  EXPECT_EQ(eval::classifyPoints(map, points), (std::vector<uint8_t>{1, 1}));  // occupancy alone
  eval::ClassifySettings gate;
  gate.max_mahalanobis = 3.0;
  EXPECT_EQ(eval::classifyPoints(map, points, gate), (std::vector<uint8_t>{1, 0}));
}

TEST(PointClassification, TheNoiseFloorKeepsPointsCentimetresOffAThinSurface) {
  // The patch is a few millimetres thick: a point 4 cm above it (sensor
  // noise, residual pose error) is many of its standard deviations away.
  const ClusteredNdtOcTree map = roadCell();
  octomap::Pointcloud points;
  points.push_back(0.3f, 0.3f, 0.34f);  // 4 cm above the surface
  points.push_back(0.3f, 0.3f, 0.5f);   // 20 cm above: a car's wheel
  eval::ClassifySettings gate;
  gate.max_mahalanobis = 3.0;
  EXPECT_EQ(eval::classifyPoints(map, points, gate), (std::vector<uint8_t>{0, 0}));
  gate.noise_floor_m = 0.03;  // 4 cm is 1.3 floors: kept; 20 cm still not
  EXPECT_EQ(eval::classifyPoints(map, points, gate), (std::vector<uint8_t>{1, 0}));
  EXPECT_EQ(eval::classifyPoints(map, points, eval::ClassifySettings::recommended()),
            (std::vector<uint8_t>{1, 0}));
  gate.noise_floor_m = -0.01;
  EXPECT_THROW(eval::classifyPoints(map, points, gate), std::invalid_argument);
}

TEST(PointClassification, CellsWithoutAGaussianDecideByOccupancy) {
  ClusteredNdtOcTree map(0.5);
  map.updateNode(octomap::point3d(10.1f, 0.1f, 0.1f), true);  // no payload, no Gaussian
  eval::ClassifySettings gate;
  gate.max_mahalanobis = 1.0;
  EXPECT_TRUE(eval::isPointKept(map, octomap::point3d(10.4f, 0.4f, 0.4f), gate));
}

TEST(PointClassification, ThreadCountDoesNotChangeTheDecisions) {
  ClusteredNdtOcTree map(0.4);
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-20.0f, 20.0f);
  for (int i = 0; i < 3000; ++i) map.updateNode(octomap::point3d(u(rng), u(rng), 0.2f * u(rng)), true);
  octomap::Pointcloud points;
  for (int i = 0; i < 40000; ++i) points.push_back(u(rng), u(rng), 0.2f * u(rng));
  eval::ClassifySettings four;
  four.threads = 4;
  const auto a = eval::classifyPoints(map, points), b = eval::classifyPoints(map, points, four);
  EXPECT_EQ(a, b);
  size_t kept = 0;
  for (uint8_t k : a) kept += k;
  EXPECT_GT(kept, 100u);
}

TEST(PointClassification, BadSettingsThrow) {
  const ClusteredNdtOcTree map(0.5);
  eval::ClassifySettings s;
  s.threads = 0;
  EXPECT_THROW(eval::classifyPoints(map, octomap::Pointcloud(), s), std::invalid_argument);
  s.threads = 1;
  s.max_mahalanobis = -1.0;
  EXPECT_THROW(eval::classifyPoints(map, octomap::Pointcloud(), s), std::invalid_argument);
}

}  // namespace
}  // namespace cndt::test
