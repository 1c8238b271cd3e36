// Scenario presets: contents, determinism, motion, and the situations each
// preset exists for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "SimTestSupport.h"
#include "cndt_octomap/SemanticKittiLabels.h"
#include "cndt_octomap/sim/GroundTruth.h"
#include "cndt_octomap/sim/Scenario.h"

namespace cndt::sim {
namespace {

TEST(SimScenario, PresetsAreListedAndUnknownOnesNamed) {
  const std::vector<std::string> expected{"tiny", "high-dynamic", "low-dynamic", "lifelong", "parking-lot"};
  EXPECT_EQ(scenarioPresets(), expected);
  try {
    makeScenario("rush-hour", 1);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("rush-hour"), std::string::npos);
    for (const auto& name : expected) EXPECT_NE(what.find(name), std::string::npos) << what;
  }
}

TEST(SimScenario, EveryPresetIsWellFormed) {
  for (const auto& name : scenarioPresets()) {
    SCOPED_TRACE(name);
    const Scenario sc = makeScenario(name, 42);
    EXPECT_EQ(sc.preset, name);
    ASSERT_FALSE(sc.traversals.empty());
    EXPECT_EQ(sc.scene.traversal_count, sc.traversals.size());
    for (size_t t = 0; t < sc.traversals.size(); ++t) {
      EXPECT_EQ(sc.traversals[t].sequence, (t < 10 ? "0" : "") + std::to_string(t));
      const size_t scans = sc.traversals[t].scans;
      if (name == "tiny") {
        EXPECT_EQ(scans, 10u);
      } else if (name == "lifelong") {
        EXPECT_GE(scans, 80u);
        EXPECT_LE(scans, 120u);
      } else {
        EXPECT_GE(scans, 100u);
        EXPECT_LE(scans, 150u);
      }
      // The ego moves 0.5-1 m per scan.
      const double step = (sensorPoseAt(sc, t, scanTime(sc, 1)).translation() -
                           sensorPoseAt(sc, t, scanTime(sc, 0)).translation()).norm();
      EXPECT_GE(step, 0.5 - 1e-9);
      EXPECT_LE(step, 1.0 + 1e-9);
    }
    std::set<uint16_t> instances;
    for (const auto& o : sc.scene.objects) {
      const SemanticLabel* label = findSemanticLabel(o.class_id);
      ASSERT_NE(label, nullptr) << o.class_id;
      EXPECT_FALSE(o.shapes.empty());
      if (o.isThing()) {
        EXPECT_TRUE(instances.insert(o.instance).second) << "instance " << o.instance << " twice";
        EXPECT_TRUE(label->group == LabelGroup::Movable || label->group == LabelGroup::Moving) << label->name;
        EXPECT_EQ(isMovingClass(o.class_id), o.isMoving()) << label->name;
      } else {
        EXPECT_EQ(label->group, LabelGroup::Static) << label->name;
        EXPECT_FALSE(o.isMoving());
      }
    }
  }
}

TEST(SimScenario, ScansPerTraversalCanBeChosen) {
  const Scenario sc = makeScenario("low-dynamic", 1, 37);
  EXPECT_EQ(sc.traversals[0].scans, 37u);
  const Scenario lifelong = makeScenario("lifelong", 1, 15);
  for (const auto& t : lifelong.traversals) EXPECT_EQ(t.scans, 15u);
  EXPECT_THROW(simulateScan(sc, 0, 37), std::out_of_range);
  EXPECT_THROW(simulateScan(sc, 1, 0), std::out_of_range);
}

TEST(SimScenario, TinyHasAParkedAndAMovingCar) {
  const Scenario sc = makeScenario("tiny", 9);
  EXPECT_EQ(sc.lidar.beams, 16);
  EXPECT_EQ(sc.lidar.azimuth_steps, 360);
  size_t parked_cars = 0, moving_cars = 0;
  for (const auto& o : sc.scene.objects) {
    parked_cars += o.class_id == 10 ? 1 : 0;
    moving_cars += o.class_id == 252 ? 1 : 0;
  }
  EXPECT_EQ(parked_cars, 1u);
  EXPECT_EQ(moving_cars, 1u);
}

TEST(SimScenario, SameSeedSameScansOtherSeedOtherScene) {
  const Scenario a = makeScenario("tiny", 5), b = makeScenario("tiny", 5), c = makeScenario("tiny", 6);
  const SimulatedScan sa = simulateScan(a, 0, 3), sb = simulateScan(b, 0, 3), sc = simulateScan(c, 0, 3);
  ASSERT_EQ(sa.points.size(), sb.points.size());
  for (size_t i = 0; i < sa.points.size(); ++i) ASSERT_EQ(sa.points[i], sb.points[i]);
  EXPECT_EQ(sa.labels, sb.labels);
  // Simulating other scans first changes nothing: each scan stands alone.
  simulateScan(a, 0, 7);
  const SimulatedScan again = simulateScan(a, 0, 3);
  EXPECT_EQ(again.labels, sa.labels);

  auto layout = [](const Scenario& s) {
    std::vector<double> v;
    for (const auto& o : s.scene.objects) v.insert(v.end(), {o.pose.x, o.pose.y, o.pose.yaw});
    return v;
  };
  EXPECT_EQ(layout(a), layout(b));
  EXPECT_NE(layout(a), layout(c));
  EXPECT_TRUE(sa.points.size() != sc.points.size() || sa.labels != sc.labels);
}

/// Centroid in the world of the points of one instance, and their count.
std::pair<Eigen::Vector3d, size_t> centroidOf(const SimulatedScan& s, uint16_t instance) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  size_t n = 0;
  for (size_t i = 0; i < s.points.size(); ++i)
    if (labelInstance(s.labels[i]) == instance) {
      sum += test::worldPoint(s, i);
      ++n;
    }
  return {n ? Eigen::Vector3d(sum / static_cast<double>(n)) : sum, n};
}

TEST(SimScenario, MovingCarPointsMoveAndParkedCarPointsStay) {
  Scenario sc = makeScenario("tiny", 4);
  sc.lidar.beams = 64;
  sc.lidar.azimuth_steps = 2000;
  const SceneObject* moving = nullptr;
  const SceneObject* parked = nullptr;
  for (const auto& o : sc.scene.objects) {
    if (o.class_id == 252) moving = &o;
    if (o.class_id == 10) parked = &o;
  }
  ASSERT_TRUE(moving && parked);
  const double speed = moving->trajectory->speeds().front();
  const double dt = 1.0 / sc.lidar.rate_hz;
  std::vector<Eigen::Vector3d> moving_c, parked_c;
  for (size_t k = 0; k < sc.traversals[0].scans; ++k) {
    const SimulatedScan s = simulateScan(sc, 0, k);
    const auto m = centroidOf(s, moving->instance);
    const auto p = centroidOf(s, parked->instance);
    ASSERT_GT(m.second, 50u) << "scan " << k;
    ASSERT_GT(p.second, 50u) << "scan " << k;
    moving_c.push_back(m.first);
    parked_c.push_back(p.first);
  }
  for (size_t k = 1; k < moving_c.size(); ++k) {
    SCOPED_TRACE(k);
    // The moving car's points shift by about speed * dt each scan, along
    // its heading (give or take which rings happen to cross it); the parked
    // car's barely (only what the sensor sees of it changes).
    const Eigen::Vector3d step = moving_c[k] - moving_c[k - 1];
    EXPECT_NEAR(step.head<2>().norm(), speed * dt, 0.4);
    const double heading = moving->trajectory->poseAt(scanTime(sc, k))->yaw;
    EXPECT_GT(step.x() * std::cos(heading) + step.y() * std::sin(heading), 0.6 * speed * dt);
    EXPECT_LT((parked_c[k] - parked_c[k - 1]).norm(), 0.15);
  }
  const double scans = static_cast<double>(moving_c.size() - 1);
  EXPECT_NEAR((moving_c.back() - moving_c.front()).head<2>().norm(), speed * dt * scans, 0.5);
  EXPECT_LT((parked_c.back() - parked_c.front()).norm(), 0.5);
}

TEST(SimScenario, HighDynamicHasMoreMovingPointsThanLowDynamic) {
  auto movingShare = [](const std::string& preset) {
    Scenario sc = makeScenario(preset, 8);
    sc.lidar.azimuth_steps = 500;
    size_t moving = 0, total = 0;
    for (size_t k : {0u, 40u, 80u}) {
      const SimulatedScan s = simulateScan(sc, 0, k);
      for (uint32_t l : s.labels) moving += isMovingClass(labelClass(l)) ? 1 : 0;
      total += s.labels.size();
    }
    return static_cast<double>(moving) / static_cast<double>(total);
  };
  const double high = movingShare("high-dynamic"), low = movingShare("low-dynamic");
  EXPECT_GT(high, 0.05);
  EXPECT_GT(low, 0.0);
  EXPECT_GT(high, 3.0 * low);
}

/// Points on the faces of a box (bottom excluded), 0.3 m apart, 5 cm outside.
std::vector<Eigen::Vector3d> boxSurfaceSamples(const BoxRecord& b) {
  std::vector<Eigen::Vector3d> pts;
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  auto add = [&](double lx, double ly, double lz) {
    pts.emplace_back(b.centre.x() + c * lx - s * ly, b.centre.y() + s * lx + c * ly, b.centre.z() + lz);
  };
  const double hx = 0.5 * b.length + 0.05, hy = 0.5 * b.width + 0.05, hz = 0.5 * b.height;
  for (double u = -hx; u <= hx; u += 0.3)
    for (double v = -hz + 0.2; v <= hz + 0.05; v += 0.3) {
      add(u, -hy, v);
      add(u, hy, v);
    }
  for (double u = -hy; u <= hy; u += 0.3)
    for (double v = -hz + 0.2; v <= hz + 0.05; v += 0.3) {
      add(-hx, u, v);
      add(hx, u, v);
    }
  for (double u = -hx; u <= hx; u += 0.3)
    for (double v = -hy; v <= hy; v += 0.3) add(u, v, hz + 0.05);
  return pts;
}

/// Which samples some scan of `traversal` has a clear line of sight to.
std::vector<bool> visibleFromRoute(const Scenario& sc, size_t traversal, const std::vector<Eigen::Vector3d>& pts) {
  std::vector<bool> seen(pts.size(), false);
  for (size_t k = 0; k < sc.traversals[traversal].scans; k += 2) {
    const double t = scanTime(sc, k);
    const SceneSnapshot scene = snapshotAt(sc.scene, traversal, t);
    const Eigen::Vector3d o = sensorPoseAt(sc, traversal, t).translation();
    for (size_t i = 0; i < pts.size(); ++i) {
      if (seen[i]) continue;
      const Eigen::Vector3d d = pts[i] - o;
      const double range = d.norm();
      if (range > sc.lidar.max_range_m) continue;
      // Within the beams' elevation fan, and nothing in between.
      const double el = std::asin(d.z() / range) * 180.0 / 3.14159265358979323846;
      if (el > sc.lidar.max_elevation_deg || el < sc.lidar.min_elevation_deg) continue;
      seen[i] = !castRay(scene, o, d / range, range - 0.02).hit;
    }
  }
  return seen;
}

TEST(SimScenario, LifelongHasADepartedCarHiddenFromTheLaterRoute) {
  const Scenario sc = makeScenario("lifelong", 42);
  ASSERT_EQ(sc.traversals.size(), 2u);
  const GroundTruth later = groundTruth(sc, 1);
  size_t left = 0, arrived = 0, stayed = 0, partly_hidden = 0;
  for (const auto& o : later.objects) {
    left += o.status == ObjectStatus::Left ? 1 : 0;
    arrived += o.status == ObjectStatus::Arrived ? 1 : 0;
    stayed += o.status == ObjectStatus::Static ? 1 : 0;
    if (o.status != ObjectStatus::Left) continue;
    EXPECT_EQ(o.first_scan, -1);
    EXPECT_EQ(o.last_scan, -1);
    const auto former = std::find_if(later.boxes.begin(), later.boxes.end(),
                                     [&](const BoxRecord& b) { return b.instance == o.instance; });
    ASSERT_NE(former, later.boxes.end());
    EXPECT_EQ(former->scan, -1);
    const auto samples = boxSurfaceSamples(*former);
    const auto seen_later = visibleFromRoute(sc, 1, samples);
    const auto seen_first = visibleFromRoute(sc, 0, samples);
    size_t hidden_later = 0, hidden_later_seen_first = 0;
    for (size_t i = 0; i < samples.size(); ++i) {
      hidden_later += seen_later[i] ? 0 : 1;
      hidden_later_seen_first += (!seen_later[i] && seen_first[i]) ? 1 : 0;
    }
    // Partly occluded: a good part of the former box is out of sight of the
    // later route, a part of that was in sight of the first (it was mapped),
    // and some of the box is still in sight.
    const double share = static_cast<double>(hidden_later) / static_cast<double>(samples.size());
    if (share > 0.3 && share < 0.99 && hidden_later_seen_first > samples.size() / 5) ++partly_hidden;
  }
  EXPECT_GE(left, 2u);
  EXPECT_GE(arrived, 1u);
  EXPECT_GT(stayed, left);
  EXPECT_GE(partly_hidden, 1u);
  // Few moving things: departures are what this preset measures.
  size_t moving = 0;
  for (const auto& o : later.objects) moving += o.motion == ObjectMotion::Moving ? 1 : 0;
  EXPECT_LE(moving, 4u);
}

/// Shortest distance between the footprints of two boxes (0 when they overlap).
double footprintGap(const BoxRecord& a, const BoxRecord& b) {
  auto inside = [](const BoxRecord& box, const Eigen::Vector2d& p) {
    const double c = std::cos(box.yaw), s = std::sin(box.yaw);
    const Eigen::Vector2d d = p - box.centre.head<2>();
    const double lx = c * d.x() + s * d.y(), ly = -s * d.x() + c * d.y();
    return Eigen::Vector2d(std::max(0.0, std::abs(lx) - 0.5 * box.length),
                           std::max(0.0, std::abs(ly) - 0.5 * box.width)).norm();
  };
  double best = 1e9;
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  for (double u = -0.5; u <= 0.5; u += 0.01)
    for (const auto& local : {Eigen::Vector2d(u * a.length, -0.5 * a.width), Eigen::Vector2d(u * a.length, 0.5 * a.width),
                              Eigen::Vector2d(-0.5 * a.length, u * a.width), Eigen::Vector2d(0.5 * a.length, u * a.width)}) {
      const Eigen::Vector2d p = a.centre.head<2>() + Eigen::Vector2d(c * local.x() - s * local.y(), s * local.x() + c * local.y());
      best = std::min(best, inside(b, p));
    }
  return best;
}

TEST(SimScenario, ParkingLotLosesExactlyOneCarBetweenSameClassNeighbours) {
  const Scenario sc = makeScenario("parking-lot", 42);
  ASSERT_EQ(sc.traversals.size(), 2u);
  const GroundTruth later = groundTruth(sc, 1);
  std::vector<const ObjectRecord*> left;
  for (const auto& o : later.objects) {
    EXPECT_NE(o.status, ObjectStatus::Arrived);
    if (o.status == ObjectStatus::Left) left.push_back(&o);
  }
  ASSERT_EQ(left.size(), 1u);
  const BoxRecord former = *std::find_if(later.boxes.begin(), later.boxes.end(),
                                         [&](const BoxRecord& b) { return b.instance == left[0]->instance; });
  size_t close_same_class = 0;
  for (const auto& b : later.boxes) {
    if (b.scan != 0) continue;
    if (later.findObject(b.instance)->class_id != left[0]->class_id) continue;
    const double gap = footprintGap(former, b);
    EXPECT_GT(gap, 0.3) << "instance " << b.instance << " overlaps the departed car";
    close_same_class += gap < 1.0 ? 1 : 0;
  }
  EXPECT_GE(close_same_class, 2u);  // one on each side
}

}  // namespace
}  // namespace cndt::sim
