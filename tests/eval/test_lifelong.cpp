// The lifelong removal curve on a hand-made two-traversal case: a map of
// the first traversal, ground truth of the second, and updates applied by
// hand between the scans.
#include <gtest/gtest.h>

#include <cmath>

#include "EvalTestSupport.h"
#include "cndt_octomap/eval/Experiments.h"
#include "cndt_octomap/eval/Lifelong.h"

namespace cndt::test {
namespace {

constexpr uint16_t kCar = 10, kRoad = 40;

sim::BoxRecord box(long scan, uint16_t instance, double x, double y) {
  sim::BoxRecord b;
  b.scan = scan;
  b.instance = instance;
  b.centre = Eigen::Vector3d(x, y, 0.75);
  b.length = 4.0;
  b.width = 2.0;
  b.height = 1.5;
  return b;
}

sim::ObjectRecord object(uint16_t instance, uint16_t class_id, sim::ObjectStatus status) {
  sim::ObjectRecord o;
  o.instance = instance;
  o.class_id = class_id;
  o.class_name = class_id == kCar ? "car" : "moving-car";
  o.status = status;
  o.motion = status == sim::ObjectStatus::Moving ? sim::ObjectMotion::Moving : sim::ObjectMotion::Static;
  return o;
}

// Car 1 left (4 cells), car 2 stayed (3 cells), car 4 arrived, car 5 drove by.
sim::GroundTruth secondTraversal() {
  sim::GroundTruth t;
  t.objects = {object(1, kCar, sim::ObjectStatus::Left), object(2, kCar, sim::ObjectStatus::Static),
               object(4, kCar, sim::ObjectStatus::Arrived), object(5, 252, sim::ObjectStatus::Moving)};
  t.boxes = {box(-1, 1, 10.0, 0.0), box(0, 2, 10.0, 10.0), box(0, 4, 20.0, 0.0), box(0, 5, 30.0, 0.0)};
  return t;
}

const std::vector<octomap::point3d> kCar1 = {{9.1f, 0.1f, 0.6f}, {10.1f, 0.1f, 0.6f}, {11.1f, 0.1f, 0.6f},
                                             {10.1f, 0.6f, 1.1f}};
const std::vector<octomap::point3d> kCar2 = {{9.6f, 10.1f, 0.6f}, {10.6f, 10.1f, 0.6f}, {10.1f, 10.6f, 1.1f}};

ClusteredNdtOcTree firstTraversalMap() {
  ClusteredNdtOcTree map(0.5);
  std::vector<LabelledCell> cells;
  for (const auto& p : kCar1) cells.push_back({p, makeLabel(kCar, 1)});
  for (const auto& p : kCar2) cells.push_back({p, makeLabel(kCar, 2)});
  cells.push_back({{9.6f, -0.4f, 0.1f}, makeLabel(kRoad, 0)});   // road under car 1: not car 1's
  cells.push_back({{30.1f, 5.1f, 0.6f}, makeLabel(kCar, 1)});    // car 1's label far from its box: not counted
  cells.push_back({{10.6f, -0.4f, 0.1f}, makeLabel(kCar, 9)});   // another instance in the box: not car 1's
  addCells(map, cells);
  return map;
}

// Rays from beside car 1's former place straight through the middle of its box.
octomap::Pointcloud raysThroughCar1(int n) {
  octomap::Pointcloud points;
  for (int i = 0; i < n; ++i) points.push_back(10.0f + 0.01f * static_cast<float>(i), 5.0f, 0.75f);
  return points;
}
const octomap::point3d kBeside(10.0f, -10.0f, 0.75f);

TEST(Lifelong, ObjectCellsAreOccupiedCellsOfItsLabelInsideItsBox) {
  const ClusteredNdtOcTree map = firstTraversalMap();
  const eval::LifelongEvaluation e(map, secondTraversal());
  ASSERT_EQ(e.departed().size(), 1u);
  EXPECT_EQ(e.departed()[0].instance, 1u);
  EXPECT_EQ(e.departed()[0].initial_cells, 4u);
  ASSERT_EQ(e.staying().size(), 1u);
  EXPECT_EQ(e.staying()[0].initial_cells, 3u);
  ASSERT_EQ(e.arrived().size(), 1u);  // the moving car is none of these
  EXPECT_NEAR(e.boxMarginM(), 0.5 * std::sqrt(3.0) * 0.5, 1e-12);
}

TEST(Lifelong, RemovalCurveScansToRemoveAndFalseRemoval) {
  ClusteredNdtOcTree map = firstTraversalMap();
  eval::LifelongEvaluation e(map, secondTraversal());

  e.addScan(map, octomap::Pointcloud(), kBeside);  // scan 0: nothing seen, nothing changes
  freeCell(map, kCar1[0]);
  freeCell(map, kCar1[1]);
  e.addScan(map, raysThroughCar1(12), kBeside);  // scan 1: seen, half gone
  freeCell(map, kCar1[2]);
  freeCell(map, kCar1[3]);
  freeCell(map, kCar2[0]);  // wrongly removed with it
  addCells(map, {{{20.1f, 0.1f, 0.6f}, makeLabel(kCar, 4)}}, octomap::point3d(20.1f, 0.1f, 30.0f));
  e.addScan(map, octomap::Pointcloud(), kBeside);  // scan 2: gone

  const eval::DepartedObject& d = e.departed()[0];
  EXPECT_EQ(d.residual, (std::vector<uint32_t>{4, 2, 0}));
  EXPECT_EQ(d.first_seen_scan, 1);
  EXPECT_EQ(d.removed_scan, 2);
  EXPECT_EQ(d.scansToRemove(), 2);
  EXPECT_EQ(d.seen_scans, 1u);  // scan 1 only
  EXPECT_EQ(d.finalResidual(), 0u);

  ASSERT_EQ(e.scans().size(), 3u);
  EXPECT_EQ(e.scans()[0].residual_cells, 4u);
  EXPECT_EQ(e.scans()[0].departed_seen, 0u);
  EXPECT_EQ(e.scans()[1].departed_seen, 1u);
  EXPECT_EQ(e.scans()[1].false_removed_cells, 0u);
  EXPECT_EQ(e.scans()[2].false_removed_cells, 1u);
  EXPECT_EQ(e.scans()[2].arrived_cells, 1u);
  EXPECT_EQ(e.staying()[0].removed_cells, 1u);
  EXPECT_EQ(e.arrived()[0].first_mapped_scan, 2);
  EXPECT_EQ(e.damagedStayingObjects(), 0u);  // 1 of 3 cells < half
}

TEST(Lifelong, ACellThatComesBackMeansNotRemovedYet) {
  ClusteredNdtOcTree map = firstTraversalMap();
  eval::LifelongEvaluation e(map, secondTraversal());
  for (const auto& p : kCar1) freeCell(map, p);
  e.addScan(map, raysThroughCar1(10), kBeside);  // scan 0: seen and gone at once
  EXPECT_EQ(e.departed()[0].scansToRemove(), 1);
  map.setNodeValue(kCar1[3], 2.0f);  // back (its label is still there)
  e.addScan(map, octomap::Pointcloud(), kBeside);
  EXPECT_EQ(e.departed()[0].removed_scan, -1);
  EXPECT_EQ(e.departed()[0].scansToRemove(), -1);
  freeCell(map, kCar1[3]);
  e.addScan(map, octomap::Pointcloud(), kBeside);
  EXPECT_EQ(e.departed()[0].removed_scan, 2);
  EXPECT_EQ(e.departed()[0].scansToRemove(), 3);
}

TEST(Lifelong, SeenNeedsEnoughRaysThroughItsFormerCells) {
  ClusteredNdtOcTree map = firstTraversalMap();
  eval::LifelongEvaluation e(map, secondTraversal());
  e.addScan(map, raysThroughCar1(9), kBeside);  // one ray short
  EXPECT_EQ(e.departed()[0].first_seen_scan, -1);
  // Ten rays through its box between two of its cells: they say nothing
  // about the cells the object had.
  octomap::Pointcloud between;
  for (int i = 0; i < 10; ++i) between.push_back(9.6f + 0.01f * static_cast<float>(i), 5.0f, 0.75f);
  e.addScan(map, between, octomap::point3d(9.6f, -10.0f, 0.75f));
  EXPECT_EQ(e.departed()[0].first_seen_scan, -1);
  e.addScan(map, raysThroughCar1(10), kBeside);
  EXPECT_EQ(e.departed()[0].first_seen_scan, 2);
  EXPECT_EQ(e.departed()[0].rays, (std::vector<uint32_t>{9, 0, 10}));
  e.addScan(map, raysThroughCar1(30), kBeside);
  EXPECT_EQ(e.departed()[0].seen_scans, 2u);  // not removed: every scan so far
  // Rays that end inside a former cell see it too (the ground now there, say).
  eval::LifelongEvaluation f(map, secondTraversal());
  octomap::Pointcloud ending;
  for (int i = 0; i < 10; ++i) ending.push_back(10.2f, 0.2f + 0.01f * static_cast<float>(i), 0.7f);
  f.addScan(map, ending, kBeside);
  EXPECT_EQ(f.departed()[0].first_seen_scan, 0);
}

TEST(Lifelong, RemovedBeforeSeenAndDamagedObjects) {
  ClusteredNdtOcTree map = firstTraversalMap();
  eval::LifelongSettings settings;
  settings.damaged_fraction = 0.3;
  eval::LifelongEvaluation e(map, secondTraversal(), settings);
  for (const auto& p : kCar1) freeCell(map, p);
  freeCell(map, kCar2[1]);
  e.addScan(map, octomap::Pointcloud(), kBeside);
  EXPECT_EQ(e.departed()[0].removed_scan, 0);
  EXPECT_EQ(e.departed()[0].scansToRemove(), 0);  // removed, never seen
  EXPECT_EQ(e.damagedStayingObjects(), 1u);       // 1 of 3 >= 0.3
}

TEST(Lifelong, BadSettingsThrow) {
  const ClusteredNdtOcTree map = firstTraversalMap();
  eval::LifelongSettings s;
  s.damaged_fraction = 0.0;
  EXPECT_THROW(eval::LifelongEvaluation(map, secondTraversal(), s), std::invalid_argument);
  s = {};
  s.min_rays_seen = 0;
  EXPECT_THROW(eval::LifelongEvaluation(map, secondTraversal(), s), std::invalid_argument);
}

// The totals both reports print: an object that was gone before its place
// was seen counts as mapped, not as seen or removed, and adds no "scans to
// remove" (it would pull the median towards 0).
TEST(LifelongTotals, RemovedOnlyCountsObjectsWhosePlaceWasSeen) {
  eval::LifelongRun run;
  eval::DepartedObject seen_removed;
  seen_removed.initial_cells = 10;
  seen_removed.first_seen_scan = 2;
  seen_removed.removed_scan = 5;
  seen_removed.residual = {10, 10, 8, 3, 1, 0, 0};
  eval::DepartedObject removed_unseen;
  removed_unseen.initial_cells = 4;
  removed_unseen.removed_scan = 1;
  removed_unseen.residual = {4, 0, 0, 0, 0, 0, 0};
  eval::DepartedObject seen_kept;
  seen_kept.initial_cells = 6;
  seen_kept.first_seen_scan = 0;
  seen_kept.residual = {6, 5, 5, 5, 5, 5, 2};
  eval::DepartedObject never_mapped;
  never_mapped.first_seen_scan = 0;
  never_mapped.removed_scan = 0;
  run.departed = {seen_removed, removed_unseen, seen_kept, never_mapped};
  eval::StayingObject staying;
  staying.initial_cells = 7;
  run.staying = {staying, eval::StayingObject{}};
  eval::LifelongScan a, b;
  a.false_removed_cells = 3;
  b.false_removed_cells = 1;
  run.curve = {a, b};
  eval::ArrivedObject arrived;
  arrived.cells = 9;
  run.arrived = {arrived};

  const eval::LifelongTotals t = eval::lifelongTotals(run);
  EXPECT_EQ(t.departed_mapped, 3u);
  EXPECT_EQ(t.departed_seen, 2u);
  EXPECT_EQ(t.departed_removed, 1u);
  ASSERT_EQ(t.scans_to_remove.size(), 1u);
  EXPECT_EQ(t.scans_to_remove[0], 4.0);  // scans 2 to 5, both counted
  EXPECT_EQ(t.residual_initial, 20u);
  EXPECT_EQ(t.residual_final, 2u);
  EXPECT_EQ(t.staying_objects, 1u);
  EXPECT_EQ(t.staying_cells, 7u);
  EXPECT_EQ(t.false_removed_final, 1u);
  EXPECT_EQ(t.false_removed_max, 3u);
  EXPECT_EQ(t.arrived_cells, 9u);
}

}  // namespace
}  // namespace cndt::test
