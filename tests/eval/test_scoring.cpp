// Both scoring rules on one ground truth: which points are ground truth,
// SA/DA under the cell rule and the benchmark's 5 cm rule, per-object
// removal and residual dynamic cells, on hand-made maps and clouds.
#include <gtest/gtest.h>

#include <stdexcept>

#include "EvalTestSupport.h"
#include "cndt_octomap/eval/PointClassification.h"
#include "cndt_octomap/eval/RadiusSearch.h"
#include "cndt_octomap/eval/Scoring.h"

namespace cndt::test {
namespace {

struct Scan {
  octomap::Pointcloud points;
  std::vector<uint32_t> labels;
  void add(float x, float y, float z, uint32_t label) {
    points.push_back(x, y, z);
    labels.push_back(label);
  }
};

TEST(Scoring, GroundTruthIsEveryClassWithinFiftyMetresInsideTheMask) {
  Scan s;
  s.add(10, 0, 0, makeLabel(0, 0));     // unlabelled counts as static
  s.add(11, 0, 0, makeLabel(1, 0));     // outlier too
  s.add(12, 0, 0, makeLabel(252, 7));   // dynamic
  s.add(49.9f, 0, 0, makeLabel(40, 0));
  s.add(50.1f, 0, 0, makeLabel(40, 0));  // beyond 50 m
  s.add(13, 0, 0, makeLabel(10, 3));    // a parked car is static
  const octomap::point3d origin(0, 0, 0);
  eval::GroundTruthCloud gt;
  const auto taken = eval::addGroundTruth(gt, s.points, s.labels, origin, {}, {});
  EXPECT_EQ(taken, (std::vector<size_t>{0, 1, 2, 3, 5}));
  EXPECT_EQ(gt.dynamic, (std::vector<uint8_t>{0, 0, 1, 0, 0}));
  ASSERT_EQ(gt.labels.size(), 5u);
  EXPECT_EQ(gt.labels[2], makeLabel(252, 7));

  // The mask restricts it, so do ignored classes and the range limits.
  eval::GroundTruthCloud masked;
  eval::GroundTruthRule rule;
  rule.ignored_classes = {0, 1};
  rule.min_range_m = 10.5;
  rule.max_range_m = 0.0;  // no limit
  const std::vector<uint8_t> mask{1, 1, 1, 0, 1, 1};
  EXPECT_EQ(eval::addGroundTruth(masked, s.points, s.labels, origin, mask, rule), (std::vector<size_t>{2, 4, 5}));
  EXPECT_THROW(eval::addGroundTruth(masked, s.points, s.labels, origin, {1, 0}, rule), std::invalid_argument);
  s.labels.pop_back();
  EXPECT_THROW(eval::addGroundTruth(masked, s.points, s.labels, origin, {}, rule), std::invalid_argument);
}

// One occupied cell [10, 10.5) x [0, 0.5) x [0, 0.5) at 0.5 m. Static points:
// one inside it, one 3 cm outside its +x face (removed by its cell, kept by
// the benchmark's rule: 4 cm from a kept point), one far away. Dynamic points
// of car 7: one inside the cell (kept), two far away (removed); of walker 8:
// one inside, one 2 cm outside (3 cm from the first: the benchmark keeps it).
struct Case {
  ClusteredNdtOcTree map{0.5};
  eval::GroundTruthCloud gt;
  std::vector<uint8_t> cell_kept;
  Case() {
    map.updateNode(octomap::point3d(10.25f, 0.25f, 0.25f), true);
    Scan s;
    s.add(10.45f, 0.25f, 0.25f, makeLabel(40, 0));  // in the cell, near its +x face at 10.5
    s.add(10.53f, 0.25f, 0.25f, makeLabel(40, 0));  // next cell
    s.add(30, 0, 0, makeLabel(50, 0));
    s.add(10.1f, 0.1f, 0.1f, makeLabel(252, 7));
    s.add(40, 0, 0, makeLabel(252, 7));
    s.add(41, 0, 0, makeLabel(252, 7));
    s.add(10.49f, 0.25f, 0.25f, makeLabel(254, 8));  // in the cell too
    s.add(10.52f, 0.25f, 0.25f, makeLabel(254, 8));  // next cell
    eval::addGroundTruth(gt, s.points, s.labels, octomap::point3d(0, 0, 0), {}, {});
    cell_kept = eval::classifyPoints(map, gt.points);
  }
};

TEST(Scoring, CellRuleAndBenchmarkRuleOnOneGroundTruth) {
  const Case c;
  EXPECT_EQ(c.cell_kept, (std::vector<uint8_t>{1, 0, 0, 1, 0, 0, 1, 0}));
  const eval::AccuracyCounts cell = eval::countAccuracy(c.gt, c.cell_kept);
  EXPECT_EQ(cell.static_points, 3u);
  EXPECT_EQ(cell.static_kept, 1u);
  EXPECT_EQ(cell.dynamic_points, 5u);
  EXPECT_EQ(cell.dynamic_removed, 3u);

  // The output cloud: the points the map keeps.
  eval::RadiusSearch output(0.05);
  for (size_t i = 0; i < c.gt.size(); ++i)
    if (c.cell_kept[i]) output.add(c.gt.points[i]);
  output.build();
  const std::vector<uint8_t> bench_kept = eval::keptByNearbyOutput(output, c.gt);
  EXPECT_EQ(bench_kept, (std::vector<uint8_t>{1, 1, 0, 1, 0, 0, 1, 1}));
  EXPECT_EQ(eval::keptByNearbyOutput(output, c.gt, c.cell_kept), bench_kept);  // the shortcut of eval dynamic
  const eval::AccuracyCounts bench = eval::countAccuracy(c.gt, bench_kept);
  EXPECT_EQ(bench.static_kept, 2u);
  EXPECT_EQ(bench.dynamic_removed, 2u);
  EXPECT_DOUBLE_EQ(bench.dynamicAccuracy(), 0.4);
}

TEST(Scoring, PerObjectRemoval) {
  const Case c;
  const auto objects = eval::objectRemoval(c.gt, c.cell_kept);
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0].label, makeLabel(252, 7));
  EXPECT_EQ(objects[0].points, 3u);
  EXPECT_EQ(objects[0].removed, 2u);
  EXPECT_EQ(objects[1].label, makeLabel(254, 8));
  EXPECT_EQ(objects[1].points, 2u);
  EXPECT_DOUBLE_EQ(objects[1].removedShare(), 0.5);
  EXPECT_THROW(eval::objectRemoval(c.gt, {1, 0}), std::invalid_argument);
  eval::GroundTruthCloud unlabelled = c.gt;
  unlabelled.labels.clear();
  EXPECT_TRUE(eval::objectRemoval(unlabelled, c.cell_kept).empty());
}

TEST(Scoring, ResidualDynamicCellsHoldDynamicPointsAndNoStaticOne) {
  Case c;
  EXPECT_EQ(eval::residualDynamicCells(c.map, c.gt), 0u);  // the one occupied cell also holds a static point
  c.map.updateNode(octomap::point3d(40.1f, 0.1f, 0.1f), true);
  c.map.updateNode(octomap::point3d(30.1f, 0.1f, 0.1f), true);
  EXPECT_EQ(eval::residualDynamicCells(c.map, c.gt), 1u);  // car 7's cell at 40 m; 30 m is static
  c.map.updateNode(octomap::point3d(40.1f, 0.1f, 0.1f), -10.0f);  // cleared
  EXPECT_EQ(eval::residualDynamicCells(c.map, c.gt), 0u);
}

}  // namespace
}  // namespace cndt::test
