// The paper's claims in miniature, on scenes built here:
// ground, a wall, box-shaped cars of a few hundred cells at 0.3 m, and an
// HDL-64E-like sensor driving past on lanes.
//   - a vacated car is removed within 5 scans, its occluded part included;
//   - a car that stays keeps every observed cell, and is not eroded while mapped;
//   - a car that arrives is in the map within 3 scans;
//   - without clustering the mode is exactly NDT-OM;
//   - the paper's failure mode, and instance-aware clustering that avoids it;
//   - a cell whose evidence disagrees with its cluster leaves it;
//   - each of the three update rules, by a scene that fails without it.

#include <gtest/gtest.h>

#include <sstream>

#include "SceneRunner.h"
#include "TempDir.h"

namespace cndt {
namespace {

using test::Box;
using test::KeySet;
using test::Scene;

constexpr double kRes = 0.3;
const uint32_t kCar = makeLabel(10, 1);
const uint32_t kOtherCar = makeLabel(10, 2);
const uint32_t kTruck = makeLabel(18, 7);
const uint32_t kWall = makeLabel(50, 0);

test::LidarPattern sensor(int azimuth_steps = 1800) {
  test::LidarPattern p = test::hdl64(azimuth_steps);
  p.max_range = 30.0;
  return p;
}

/// First lane along y = 0 outbound, second along y = 8 back: both sides.
std::vector<Eigen::Vector3d> bothSides(double step) {
  auto poses = test::lane(0, 40, 0, step);
  const auto back = test::lane(40, 0, 8, step);
  poses.insert(poses.end(), back.begin(), back.end());
  return poses;
}

Box wallBehind() { return {Eigen::Vector3d(-10, 12, 0), Eigen::Vector3d(50, 12.5, 5), kWall}; }

/// The cluster of a set of cells (of the first one that has one).
uint32_t clusterOf(const ClusteredNdtOcTree& tree, const KeySet& cells) {
  for (const auto& t : cells)
    if (const auto* n = tree.search(test::tupleKey(t)); n && n->getClusterId() != 0)
      return n->getClusterId();
  return 0;
}

bool observedThisScan(const ClusteredNdtOcTree& tree, uint32_t cluster) {
  if (!tree.clusters().isLive(cluster)) return false;
  const auto& c = tree.clusters().cluster(cluster);
  return c.last_scan == tree.scanCount() && c.observed_passes > 0.0f;
}

// ---- vacated object, occluded part -----------------------------------------------

struct VacatedRun {
  size_t car_cells = 0;
  size_t hidden_cells = 0;          ///< car cells NDT-OM got no evidence on in traversal 2
  int first_seen = -1;              ///< first scan of traversal 2 with a decisive pass on the car
  std::vector<size_t> remaining;    ///< car cells still occupied after each scan of traversal 2
  size_t hidden_remaining_ndt = 0;  ///< hidden cells NDT-OM still holds at the end
};

// A parked car mapped from both sides; it leaves, and a tall truck that
// arrives in front of its former place hides most of it from the one lane
// of the second traversal.
VacatedRun runVacated(const std::function<void(ClusteringSettings&)>& tweak = {}) {
  Scene scene;
  scene.boxes.push_back(test::carBox(20, 5, kCar));
  Box truck{Eigen::Vector3d(19.5, 3.0, 0), Eigen::Vector3d(27, 3.9, 3.5), kTruck};
  truck.present = false;
  scene.boxes.push_back(truck);
  scene.boxes.push_back(wallBehind());
  ClusteredNdtOcTree cndt = test::makeMap(UpdateMode::ClusteredNdtOm, kRes, tweak);
  ClusteredNdtOcTree ndt = test::makeMap(UpdateMode::NdtOm, kRes);
  test::drive(scene, bothSides(1.0), {&cndt, &ndt}, sensor());
  const KeySet car = test::occupiedCellsOf(cndt, kCar);
  const KeySet car_ndt = test::occupiedCellsOf(ndt, kCar);
  std::vector<std::pair<octomap::OcTreeKey, float>> before;
  for (const auto& t : car_ndt) before.emplace_back(test::tupleKey(t), ndt.search(test::tupleKey(t))->getLogOdds());
  const uint32_t cluster = clusterOf(cndt, car);

  scene.boxes[0].present = false;
  scene.boxes[1].present = true;
  VacatedRun run;
  run.car_cells = car.size();
  test::drive(scene, test::lane(0, 40, 0, 1.0), {&cndt, &ndt}, sensor(), [&](size_t i) {
    if (run.first_seen < 0 && observedThisScan(cndt, cluster)) run.first_seen = static_cast<int>(i);
    run.remaining.push_back(test::stillOccupied(cndt, car));
  });
  for (const auto& [key, l] : before) {
    const auto* n = ndt.search(key);
    if (n->getLogOdds() != l) continue;  // NDT-OM saw it in traversal 2
    ++run.hidden_cells;
    run.hidden_remaining_ndt += ndt.isNodeOccupied(n);
  }
  return run;
}

// The default run is shared by the tests that need it.
const VacatedRun& defaultVacatedRun() {
  static const VacatedRun run = runVacated();
  return run;
}

TEST(VacatedObject, ClusteredNdtOmRemovesAllCellsOccludedIncludedWithinFiveScans) {
  const VacatedRun& run = defaultVacatedRun();
  EXPECT_GT(run.car_cells, 150u);  // a car of a few hundred cells
  ASSERT_GE(run.first_seen, 0) << "traversal 2 never saw the former place";
  ASSERT_LT(static_cast<size_t>(run.first_seen + 5), run.remaining.size());
  EXPECT_EQ(run.remaining[run.first_seen + 5], 0u)
      << "cells left 5 scans after the former place was first seen";
  EXPECT_EQ(run.remaining.back(), 0u);
  // NDT-OM keeps the cells that traversal 2 never observed, indefinitely.
  EXPECT_GT(run.hidden_cells, 50u);
  EXPECT_EQ(run.hidden_remaining_ndt, run.hidden_cells);
}

TEST(VacatedObject, PaperPearsonTestIsSlowerAndLeavesResidue) {
  const VacatedRun& beta = defaultVacatedRun();
  const VacatedRun pearson = runVacated([](ClusteringSettings& s) {
    s.membership_test = MembershipTest::PearsonPValue;
  });
  ASSERT_GE(pearson.first_seen, 0);
  const size_t at5 = pearson.remaining[pearson.first_seen + 5];
  ::testing::Test::RecordProperty("pearson_cells_left_after_5_scans", static_cast<int>(at5));
  ::testing::Test::RecordProperty("pearson_cells_left_at_end", static_cast<int>(pearson.remaining.back()));
  std::printf("Pearson p-value: %zu of %zu car cells left 5 scans after first sight, %zu at the end\n",
              at5, pearson.car_cells, pearson.remaining.back());
  EXPECT_GT(at5, beta.remaining[beta.first_seen + 5]);
}

// Rule 2 matters when the part that traversal 2 sees is cleared before the
// shared evidence has cleared the rest. Here that visible end was seen only
// briefly in traversal 1 (its log-odds set low) while the hidden rest is
// saturated, and the sensor then stands looking at the visible end.
size_t hiddenLeftAfterThreeScans(bool keep_ghosts) {
  Scene scene;
  scene.boxes.push_back(test::carBox(20, 5, kCar));
  Box truck{Eigen::Vector3d(19.5, 3.0, 0), Eigen::Vector3d(27, 3.9, 3.5), kTruck};
  truck.present = false;
  scene.boxes.push_back(truck);
  scene.boxes.push_back(wallBehind());
  ClusteredNdtOcTree tree = test::makeMap(UpdateMode::ClusteredNdtOm, kRes, [&](ClusteringSettings& s) {
    s.keep_ghosts = keep_ghosts;
  });
  test::drive(scene, bothSides(2.0), {&tree}, sensor(900));
  KeySet hidden;
  for (const auto& t : test::occupiedCellsOf(tree, kCar)) {
    if (tree.keyToCoord(test::tupleKey(t)).x() < 19.6)
      tree.setNodeValue(test::tupleKey(t), 3.0f);  // the briefly seen end
    else
      hidden.insert(t);
  }
  EXPECT_GT(hidden.size(), 80u);
  scene.boxes[0].present = false;
  scene.boxes[1].present = true;
  test::drive(scene, std::vector<Eigen::Vector3d>(3, Eigen::Vector3d(8, 0, 1.7)), {&tree}, sensor(900));
  return test::stillOccupied(tree, hidden);
}

TEST(UpdateRules, WithoutGhostsTheHiddenRestOutlivesTheVisibleEnd) {
  // Rule 2 off: the visible end is cleared at once and leaves the cluster,
  // and the rays through its place no longer speak for the object.
  EXPECT_EQ(hiddenLeftAfterThreeScans(true), 0u);
  EXPECT_GT(hiddenLeftAfterThreeScans(false), 50u);
}

// ---- kept object ---------------------------------------------------------------------

TEST(KeptObject, ParkedCarKeepsEveryObservedCellForTwoHundredScans) {
  Scene scene;
  scene.boxes.push_back(test::carBox(20, 5, kCar));
  scene.boxes.push_back(wallBehind());
  ClusteredNdtOcTree cndt = test::makeMap(UpdateMode::ClusteredNdtOm, kRes);
  ClusteredNdtOcTree ndt = test::makeMap(UpdateMode::NdtOm, kRes);
  // Back and forth past the car: 5 passes of 40 scans.
  std::vector<Eigen::Vector3d> poses;
  for (int pass = 0; pass < 5; ++pass) {
    const auto l = pass % 2 == 0 ? test::lane(0, 39, 0, 1.0) : test::lane(39, 0, 0, 1.0);
    poses.insert(poses.end(), l.begin(), l.end());
  }
  ASSERT_EQ(poses.size(), 200u);
  // A cell counts as observed once it holds 10 points: single far returns
  // (1-4 points at 20-30 m) are noise in both models.
  KeySet ever_c, ever_n;
  size_t worst_c = 0, worst_n = 0;  // most observed cells no longer occupied at once
  test::drive(scene, poses, {&cndt, &ndt}, sensor(900), [&](size_t) {
    for (auto [tree, ever, worst] : {std::tuple{&cndt, &ever_c, &worst_c}, std::tuple{&ndt, &ever_n, &worst_n}}) {
      for (const auto& t : test::observedCellsOf(*tree, kCar, 10.0f)) {
        ever->insert(t);
      }
      *worst = std::max(*worst, ever->size() - test::stillOccupied(*tree, *ever));
    }
  });
  EXPECT_GT(ever_c.size(), 100u);
  EXPECT_EQ(test::stillOccupied(cndt, ever_c), ever_c.size());
  EXPECT_EQ(test::stillOccupied(ndt, ever_n), ever_n.size());
  EXPECT_EQ(worst_c, 0u) << "c-ndt-om eroded the car while mapping it";
  EXPECT_EQ(worst_n, 0u) << "ndt-om eroded the car while mapping it";
  EXPECT_EQ(cndt.clusters().count(), 1u);  // one object, one cluster
}

TEST(UpdateRules, SharingEverythingErodesTheCarThatStays) {
  // Rule 1 off: misses of cells without a Gaussian and grazing passes are
  // shared too, and the object is eaten while it is being mapped.
  Scene scene;
  scene.boxes.push_back(test::carBox(20, 5, kCar));
  scene.boxes.push_back(wallBehind());
  ClusteredNdtOcTree decisive = test::makeMap(UpdateMode::ClusteredNdtOm, kRes);
  ClusteredNdtOcTree everything = test::makeMap(UpdateMode::ClusteredNdtOm, kRes, [](ClusteringSettings& s) {
    s.share_decisive_only = false;
  });
  test::drive(scene, test::lane(0, 39, 0, 1.0), {&decisive, &everything}, sensor(900));
  const size_t kept = test::occupiedCellsOf(decisive, kCar).size();
  const size_t eroded = test::occupiedCellsOf(everything, kCar).size();
  std::printf("car cells after a drive-by: %zu sharing decisive evidence, %zu sharing everything\n",
              kept, eroded);
  EXPECT_LT(eroded + 5, kept);
}

// ---- arrival --------------------------------------------------------------------------

TEST(Arrival, ACarThatAppearsInFreeSpaceIsInTheMapWithinThreeScans) {
  Scene scene;
  Box car = test::carBox(15, 5, kCar);
  car.present = false;
  scene.boxes.push_back(car);
  scene.boxes.push_back(wallBehind());
  ClusteredNdtOcTree cndt = test::makeMap(UpdateMode::ClusteredNdtOm, kRes);
  ClusteredNdtOcTree ndt = test::makeMap(UpdateMode::NdtOm, kRes);
  // Free space first: the sensor waits at x = 5 for 20 scans (the cells the
  // car will fill reach the free clamp).
  const std::vector<Eigen::Vector3d> still(20, Eigen::Vector3d(5, 0, 1.7));
  test::drive(scene, still, {&cndt, &ndt}, sensor());
  scene.boxes[0].present = true;
  // What one scan of the car would map into an empty map: the target.
  ClusteredNdtOcTree fresh = test::makeMap(UpdateMode::ClusteredNdtOm, kRes);
  test::drive(scene, {Eigen::Vector3d(5, 0, 1.7)}, {&fresh}, sensor());
  const KeySet target = test::observedCellsOf(fresh, kCar, 10.0f);  // its well-observed cells
  ASSERT_GT(target.size(), 50u);
  test::drive(scene, std::vector<Eigen::Vector3d>(3, Eigen::Vector3d(5, 0, 1.7)), {&cndt, &ndt}, sensor());
  EXPECT_EQ(test::stillOccupied(cndt, target), target.size());
  EXPECT_EQ(test::stillOccupied(ndt, target), target.size());
}

// ---- independence ----------------------------------------------------------------------

void expectSameNodes(const ClusteredNdtOcTree& a, const ClusteredNdtOcTree& b) {
  ASSERT_EQ(a.size(), b.size());
  auto ia = a.begin_tree(), ib = b.begin_tree();
  for (; ia != a.end_tree(); ++ia, ++ib) {
    ASSERT_EQ(ia.getKey(), ib.getKey());
    ASSERT_EQ(ia.getDepth(), ib.getDepth());
    ASSERT_TRUE(*ia == *ib) << "log-odds " << ia->getLogOdds() << " vs " << ib->getLogOdds();
  }
}

TEST(Independence, WithoutClusteringOrWithZeroClusterWeightItIsExactlyNdtOm) {
  Scene scene;
  scene.boxes.push_back(test::carBox(20, 5, kCar));
  scene.boxes.push_back(test::carBox(24.7, 5, kOtherCar));
  scene.boxes.push_back(wallBehind());
  ClusteredNdtOcTree ndt = test::makeMap(UpdateMode::NdtOm, kRes);
  ClusteredNdtOcTree off = test::makeMap(UpdateMode::ClusteredNdtOm, kRes, [](ClusteringSettings& s) { s.enabled = false; });
  ClusteredNdtOcTree zero = test::makeMap(UpdateMode::ClusteredNdtOm, kRes, [](ClusteringSettings& s) { s.w_cluster = 0.0; });
  ClusteredNdtOcTree on = test::makeMap(UpdateMode::ClusteredNdtOm, kRes);
  test::drive(scene, test::lane(0, 30, 0, 2.0), {&ndt, &off, &zero, &on}, sensor(900));
  scene.boxes[0].present = false;  // a departure, so that clusters would matter
  test::drive(scene, test::lane(0, 30, 0, 2.0), {&ndt, &off, &zero, &on}, sensor(900));
  expectSameNodes(off, ndt);
  expectSameNodes(zero, ndt);
  EXPECT_EQ(off.clusters().count(), 0u);
  EXPECT_GT(on.clusters().count(), 0u);
  // ...and with clustering on, the same scans do give another map.
  bool differs = on.size() != ndt.size();
  for (auto it = ndt.begin_leafs(); it != ndt.end_leafs() && !differs; ++it) {
    const auto* other = on.search(it.getKey());
    differs = !other || other->getLogOdds() != it->getLogOdds();
  }
  EXPECT_TRUE(differs);
}

// ---- the paper's failure mode -----------------------------------------------------------

struct RowRun {
  size_t left_cells = 0, stayed_cells = 0;
  size_t left_remaining = 0, stayed_remaining = 0;
};

// Two cars of one class parked bumper to bumper (0.2 m apart: neighbouring
// cells). The first leaves; a wall that arrives hides the one that stays.
RowRun runRow(bool instance_aware) {
  Scene scene;
  scene.boxes.push_back({Eigen::Vector3d(12.95, 4.1, 0.35), Eigen::Vector3d(17.35, 5.9, 1.5), kCar});
  scene.boxes.push_back({Eigen::Vector3d(17.55, 4.1, 0.35), Eigen::Vector3d(21.95, 5.9, 1.5), kOtherCar});
  Box wall{Eigen::Vector3d(17.0, 3.5, 0), Eigen::Vector3d(23.0, 3.9, 3.5), kWall};
  wall.present = false;
  scene.boxes.push_back(wall);
  scene.boxes.push_back(wallBehind());
  ClusteredNdtOcTree tree = test::makeMap(UpdateMode::ClusteredNdtOm, kRes, [&](ClusteringSettings& s) {
    s.instance_aware = instance_aware;
  });
  test::drive(scene, bothSides(1.5), {&tree}, sensor(900));
  const KeySet left = test::occupiedCellsOf(tree, kCar), stayed = test::occupiedCellsOf(tree, kOtherCar);
  scene.boxes[0].present = false;
  scene.boxes[2].present = true;
  test::drive(scene, test::lane(0, 16, 0, 1.0), {&tree}, sensor(900));
  return {left.size(), stayed.size(), test::stillOccupied(tree, left), test::stillOccupied(tree, stayed)};
}

TEST(FailureMode, ClassOnlyClusteringRemovesTheCarThatStayedInstanceAwareKeepsIt) {
  const RowRun class_only = runRow(false);
  const RowRun instance_aware = runRow(true);
  ASSERT_GT(class_only.stayed_cells, 100u);
  EXPECT_EQ(class_only.left_remaining, 0u);
  EXPECT_LT(class_only.stayed_remaining, class_only.stayed_cells / 10) << "the paper's failure mode";
  EXPECT_EQ(instance_aware.left_remaining, 0u);
  EXPECT_EQ(instance_aware.stayed_remaining, instance_aware.stayed_cells);
}

// ---- membership ------------------------------------------------------------------------

TEST(Membership, CellsThatDisagreeWithTheirClusterLeaveIt) {
  // A rack on the car's back is part of the object while it is there; it is
  // taken off, the car stays. The rack's cells now see decisive passes while
  // the rest of the car sees hits: their membership falls below the
  // threshold and they leave, and the car stays whole.
  Scene scene;
  scene.boxes.push_back(test::carBox(20, 5, kCar));
  scene.boxes.push_back({Eigen::Vector3d(22.2, 4.4, 0.35), Eigen::Vector3d(23.4, 5.6, 1.2), kCar});
  scene.boxes.push_back(wallBehind());
  ClusteredNdtOcTree tree = test::makeMap(UpdateMode::ClusteredNdtOm, kRes);
  test::drive(scene, bothSides(1.0), {&tree}, sensor(900));
  KeySet rack, body;
  for (const auto& t : test::occupiedCellsOf(tree, kCar))
    (tree.keyToCoord(test::tupleKey(t)).x() > 22.25 ? rack : body).insert(t);
  const uint32_t cluster = clusterOf(tree, body);
  ASSERT_GT(rack.size(), 20u);
  ASSERT_EQ(clusterOf(tree, rack), cluster);
  scene.boxes[1].present = false;
  test::drive(scene, bothSides(1.0), {&tree}, sensor(900));
  size_t left = 0;
  for (const auto& t : rack) left += tree.search(test::tupleKey(t))->getClusterId() != cluster;
  EXPECT_GT(left, rack.size() / 2);
  EXPECT_EQ(test::stillOccupied(tree, body), body.size());
}

TEST(UpdateRules, ANewOccupantIsNotTheOldObject) {
  // The car leaves and a bicycle is parked where its front was. With rule 3
  // the bicycle's hits take those cells out of the car's cluster and they
  // start anew as the bicycle's cells: the bicycle stays in the map all along.
  // Without it they stay members of the car and are erased with it (to come
  // back only later, from their own hits).
  struct Result {
    size_t cells = 0, occupied = 0, labelled_bicycle = 0, in_car_cluster = 0;
    size_t fewest_occupied = SIZE_MAX;  // over traversal 2
    bool car_cluster_alive = false;
  };
  auto run = [](bool eject) {
    Scene scene;
    scene.boxes.push_back(test::carBox(20, 5, kCar));
    Box bicycle{Eigen::Vector3d(17.9, 4.4, 0.35), Eigen::Vector3d(19.0, 5.6, 1.3), makeLabel(11, 9)};
    bicycle.present = false;
    scene.boxes.push_back(bicycle);
    scene.boxes.push_back(wallBehind());
    ClusteredNdtOcTree tree = test::makeMap(UpdateMode::ClusteredNdtOm, kRes, [&](ClusteringSettings& s) {
      s.eject_new_occupant = eject;
    });
    test::drive(scene, bothSides(2.0), {&tree}, sensor(900));
    const KeySet car = test::occupiedCellsOf(tree, kCar);
    const uint32_t car_cluster = clusterOf(tree, car);
    KeySet bicycle_cells;  // the car's cells the bicycle's front face falls in
    for (const auto& t : car) {
      const auto c = tree.keyToCoord(test::tupleKey(t));
      if (c.x() < 18.0 && c.y() > 4.4 && c.y() < 5.6 && c.z() > 0.35 && c.z() < 1.3)
        bicycle_cells.insert(t);
    }
    scene.boxes[0].present = false;
    scene.boxes[1].present = true;
    Result r;
    test::drive(scene, test::lane(0, 40, 0, 1.0), {&tree}, sensor(900), [&](size_t) {
      r.fewest_occupied = std::min(r.fewest_occupied, test::stillOccupied(tree, bicycle_cells));
    });
    r.cells = bicycle_cells.size();
    for (const auto& t : bicycle_cells) {
      const auto* n = tree.search(test::tupleKey(t));
      if (!tree.isNodeOccupied(n)) continue;
      ++r.occupied;
      r.labelled_bicycle += n->getLabel() == 11;
      r.in_car_cluster += n->getClusterId() == car_cluster;
    }
    r.car_cluster_alive = tree.clusters().isLive(car_cluster) &&
                          tree.clusters().cluster(car_cluster).label == 10;
    return r;
  };
  const Result with_rule = run(true), without_rule = run(false);
  ASSERT_GT(with_rule.cells, 5u);
  EXPECT_EQ(with_rule.fewest_occupied, with_rule.cells);  // the bicycle is in the map all along
  EXPECT_EQ(with_rule.labelled_bicycle, with_rule.occupied);
  EXPECT_EQ(with_rule.in_car_cluster, 0u);
  EXPECT_FALSE(with_rule.car_cluster_alive);
  std::printf("without rule 3: as few as %zu of %zu bicycle cells occupied during traversal 2\n",
              without_rule.fewest_occupied, without_rule.cells);
  EXPECT_LT(without_rule.fewest_occupied, without_rule.cells / 2);
}

// ---- save, load, continue ---------------------------------------------------------------

TEST(Persistence, SavedAndReloadedMapContinuesExactly) {
  Scene scene;
  scene.boxes.push_back(test::carBox(12, 5, kCar));
  scene.boxes.push_back(test::carBox(22, 5, kOtherCar));
  scene.boxes.push_back(wallBehind());
  auto poses = test::lane(0, 39, 0, 1.0);  // 40 scans
  ClusteredNdtOcTree straight = test::makeMap(UpdateMode::ClusteredNdtOm, kRes);
  ClusteredNdtOcTree first_half = test::makeMap(UpdateMode::ClusteredNdtOm, kRes);
  std::vector<Eigen::Vector3d> a(poses.begin(), poses.begin() + 20), b(poses.begin() + 20, poses.end());
  Scene moving = scene;
  auto runAll = [&](const std::vector<Eigen::Vector3d>& p, ClusteredNdtOcTree& t, size_t offset) {
    test::drive(moving, p, {&t}, sensor(900), [&](size_t i) {
      // The first car leaves half way, so clusters, ghosts and memberships
      // are all in play at the cut.
      moving.boxes[0].present = offset + i < 15;
    });
  };
  moving.boxes[0].present = true;
  runAll(poses, straight, 0);
  moving.boxes[0].present = true;
  runAll(a, first_half, 0);
  ASSERT_GT(first_half.clusters().count(), 0u);
  test::TempDir dir;
  first_half.write(dir.file("half.ot"));
  ClusteredNdtOcTree resumed(dir.file("half.ot"));
  runAll(b, resumed, 20);
  EXPECT_TRUE(resumed == straight);
  std::ostringstream s1, s2;
  resumed.write(s1);
  straight.write(s2);
  EXPECT_EQ(s1.str(), s2.str());
}

}  // namespace
}  // namespace cndt
