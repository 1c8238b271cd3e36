// Point-wise SA/DA/AA (DynamicMap Benchmark definitions) on a hand-built
// map and point set.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "EvalTestSupport.h"
#include "cndt_octomap/eval/PointAccuracy.h"

namespace cndt::test {
namespace {

struct Case {
  ClusteredNdtOcTree map{0.5};
  octomap::Pointcloud points;
  std::vector<uint32_t> labels;
  octomap::point3d origin{0.0f, 0.0f, 0.0f};
  void add(float x, float y, float z, uint32_t label) {
    points.push_back(x, y, z);
    labels.push_back(label);
  }
};

// Occupied: the cells around (10, 0, 0) and (20, 0, 0). Static points: 3 in
// the first, 1 in unknown space. Dynamic points: 1 in the second (kept: not
// removed), 3 in unknown space (removed).
Case handBuilt() {
  Case c;
  c.map.updateNode(octomap::point3d(10.1f, 0.1f, 0.1f), true);
  c.map.updateNode(octomap::point3d(20.1f, 0.1f, 0.1f), true);
  c.add(10.05f, 0.05f, 0.05f, makeLabel(40, 0));
  c.add(10.2f, 0.2f, 0.2f, makeLabel(50, 0));
  c.add(10.4f, 0.4f, 0.1f, makeLabel(10, 5));  // a parked car is static
  c.add(30.0f, 0.0f, 0.0f, makeLabel(40, 0));
  c.add(20.2f, 0.2f, 0.2f, makeLabel(252, 2));
  c.add(40.0f, 0.0f, 0.0f, makeLabel(252, 2));
  c.add(41.0f, 0.0f, 0.0f, makeLabel(254, 3));
  c.add(42.0f, 0.0f, 0.0f, makeLabel(259, 4));
  return c;
}

TEST(PointAccuracy, HandBuiltMapAndPoints) {
  const Case c = handBuilt();
  const eval::AccuracyCounts r = eval::countPointAccuracy(c.map, c.points, c.labels, c.origin);
  EXPECT_EQ(r.static_points, 4u);
  EXPECT_EQ(r.static_kept, 3u);
  EXPECT_EQ(r.dynamic_points, 4u);
  EXPECT_EQ(r.dynamic_removed, 3u);
  EXPECT_DOUBLE_EQ(r.staticAccuracy(), 0.75);
  EXPECT_DOUBLE_EQ(r.dynamicAccuracy(), 0.75);
  EXPECT_DOUBLE_EQ(r.associatedAccuracy(), 0.75);
}

TEST(PointAccuracy, UnlabelledOutliersAndPointsOutOfRangeAreNotCounted) {
  Case c = handBuilt();
  c.add(10.1f, 0.1f, 0.1f, makeLabel(0, 0));   // unlabelled
  c.add(10.1f, 0.1f, 0.1f, makeLabel(1, 0));   // outlier
  c.add(1.0f, 0.0f, 0.0f, makeLabel(40, 0));   // closer than min_range
  c.add(200.0f, 0.0f, 0.0f, makeLabel(252, 0));  // beyond max_range
  const eval::AccuracyCounts r = eval::countPointAccuracy(c.map, c.points, c.labels, c.origin);
  EXPECT_EQ(r.static_points, 4u);
  EXPECT_EQ(r.dynamic_points, 4u);
}

TEST(PointAccuracy, FreeCellsDoNotKeepPoints) {
  Case c = handBuilt();
  c.map.updateNode(octomap::point3d(10.1f, 0.1f, 0.1f), -5.0f);  // now free
  const eval::AccuracyCounts r = eval::countPointAccuracy(c.map, c.points, c.labels, c.origin);
  EXPECT_EQ(r.static_kept, 0u);
  EXPECT_DOUBLE_EQ(r.associatedAccuracy(), 0.0);
}

TEST(PointAccuracy, CountsAddUpOverScans) {
  const Case c = handBuilt();
  eval::AccuracyCounts total;
  for (int scan = 0; scan < 3; ++scan) total += eval::countPointAccuracy(c.map, c.points, c.labels, c.origin);
  EXPECT_EQ(total.static_points, 12u);
  EXPECT_EQ(total.dynamic_removed, 9u);
  EXPECT_DOUBLE_EQ(total.staticAccuracy(), 0.75);
}

TEST(PointAccuracy, EmptyClassesGiveZeroNotNaN) {
  const eval::AccuracyCounts none;
  EXPECT_DOUBLE_EQ(none.staticAccuracy(), 0.0);
  EXPECT_DOUBLE_EQ(none.dynamicAccuracy(), 0.0);
  EXPECT_FALSE(std::isnan(none.associatedAccuracy()));
}

TEST(PointAccuracy, ThreadCountDoesNotChangeTheCounts) {
  Case c;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-30.0f, 30.0f);
  for (int i = 0; i < 2000; ++i) c.map.updateNode(octomap::point3d(u(rng), u(rng), 0.5f * u(rng)), true);
  for (int i = 0; i < 50000; ++i) c.add(u(rng), u(rng), 0.5f * u(rng), makeLabel(i % 3 ? 40 : 252, 0));
  eval::AccuracySettings one, four;
  four.threads = 4;
  const auto a = eval::countPointAccuracy(c.map, c.points, c.labels, c.origin, one);
  const auto b = eval::countPointAccuracy(c.map, c.points, c.labels, c.origin, four);
  EXPECT_EQ(a.static_kept, b.static_kept);
  EXPECT_EQ(a.dynamic_removed, b.dynamic_removed);
  EXPECT_EQ(a.static_points + a.dynamic_points, b.static_points + b.dynamic_points);
  EXPECT_GT(a.static_kept, 0u);
}

TEST(PointAccuracy, MismatchedSizesThrow) {
  Case c = handBuilt();
  c.labels.pop_back();
  EXPECT_THROW(eval::countPointAccuracy(c.map, c.points, c.labels, c.origin), std::invalid_argument);
}

}  // namespace
}  // namespace cndt::test
