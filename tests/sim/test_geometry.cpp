// Shapes, ground cross-section and the ray caster.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cndt_octomap/SemanticKittiLabels.h"
#include "cndt_octomap/sim/Ground.h"
#include "cndt_octomap/sim/RayCaster.h"
#include "cndt_octomap/sim/Shape.h"

namespace cndt::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

WorldShape makeShape(ShapeKind kind, Eigen::Vector3d centre, Eigen::Vector3d half, double yaw, uint32_t label) {
  Shape s;
  s.kind = kind;
  s.half_size = half;
  s.yaw = yaw;
  return placeShape(s, centre.x(), centre.y(), centre.z() - s.centre.z(), 0.0, label);
}

/// A street cross-section: road |y| < 3.5 at z = 0, sidewalks 3.5 < |y| < 6.5
/// at z = 0.15, terrain beyond at 0.15.
GroundProfile street() {
  return makeCrossSection(-6.5, {{0.0, 0.15, 72, 0.3f},
                                 {3.0, 0.15, 48, 0.35f},
                                 {7.0, 0.0, 40, 0.2f},
                                 {3.0, 0.15, 48, 0.35f},
                                 {0.0, 0.15, 72, 0.3f}});
}

Eigen::Vector3d direction(double azimuth, double elevation) {
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
}

TEST(SimGeometry, RayThroughTwoBoxesReturnsTheNearer) {
  const WorldShape near = makeShape(ShapeKind::Box, {10, 0, 1}, {1, 1, 1}, 0, makeLabel(10, 1));
  const WorldShape far = makeShape(ShapeKind::Box, {20, 0, 1.5}, {1, 1, 1.5}, 0, makeLabel(18, 2));
  for (const auto& shapes : {std::vector<WorldShape>{near, far}, std::vector<WorldShape>{far, near}}) {
    const SceneSnapshot scene(GroundProfile(), shapes);
    const RayHit hit = castRay(scene, {0, 0, 1}, {1, 0, 0}, 100.0);
    ASSERT_TRUE(hit.hit);
    EXPECT_NEAR(hit.distance_m, 9.0, 1e-12);
    EXPECT_EQ(hit.label, makeLabel(10, 1));
    EXPECT_NEAR(hit.normal.x(), -1.0, 1e-12);
  }
  // Above the near box only the far one is in the way.
  const SceneSnapshot scene(GroundProfile(), {near, far});
  const RayHit high = castRay(scene, {0, 0, 2.5}, {1, 0, 0}, 100.0);
  ASSERT_TRUE(high.hit);
  EXPECT_NEAR(high.distance_m, 19.0, 1e-12);
  EXPECT_EQ(high.label, makeLabel(18, 2));
  // Nothing within range: no hit (a level ray never meets flat ground).
  EXPECT_FALSE(castRay(scene, {0, 0, 1}, {1, 0, 0}, 8.5).hit);
}

TEST(SimGeometry, DownwardRayHitsTheGroundAtTheRightDistance) {
  const SceneSnapshot scene(GroundProfile(), {});
  const double el = -30.0 * kPi / 180.0;
  const RayHit hit = castRay(scene, {3, 0, 1.73}, direction(0.7, el), 100.0);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.distance_m, 1.73 / std::sin(30.0 * kPi / 180.0), 1e-12);
  EXPECT_EQ(labelClass(hit.label), 72);
  EXPECT_EQ(labelInstance(hit.label), 0);
  EXPECT_NEAR(hit.normal.z(), 1.0, 1e-12);
}

TEST(SimGeometry, KerbAndSidewalkHeights) {
  const GroundProfile ground = street();
  EXPECT_DOUBLE_EQ(ground.heightAt(0.0), 0.0);
  EXPECT_EQ(ground.classAt(0.0), 40);
  EXPECT_DOUBLE_EQ(ground.heightAt(4.0), 0.15);
  EXPECT_EQ(ground.classAt(4.0), 48);
  EXPECT_EQ(ground.classAt(-5.0), 48);
  EXPECT_EQ(ground.classAt(-50.0), 72);
  EXPECT_EQ(ground.classAt(50.0), 72);

  const SceneSnapshot scene(ground, {});
  const Eigen::Vector3d o(0, 0, 1.73);
  // Aimed at z = 0 beyond the kerb, high enough to clear it: lands on the
  // sidewalk's top at 0.15 m.
  {
    const Eigen::Vector3d d = Eigen::Vector3d(0, 5.0, -1.73).normalized();
    const RayHit hit = castRay(scene, o, d, 100.0);
    ASSERT_TRUE(hit.hit);
    const Eigen::Vector3d p = o + hit.distance_m * d;
    EXPECT_NEAR(p.z(), 0.15, 1e-12);
    EXPECT_EQ(labelClass(hit.label), 48);
  }
  // Aimed just past the kerb: too low to clear it, so it meets the kerb's face.
  {
    const Eigen::Vector3d d = Eigen::Vector3d(0.3, 3.6, -1.73).normalized();
    const RayHit hit = castRay(scene, o, d, 100.0);
    ASSERT_TRUE(hit.hit);
    const Eigen::Vector3d p = o + hit.distance_m * d;
    EXPECT_NEAR(p.y(), 3.5, 1e-12);
    EXPECT_GT(p.z(), 0.0);
    EXPECT_LT(p.z(), 0.15);
    EXPECT_EQ(labelClass(hit.label), 48);
    EXPECT_NEAR(hit.normal.y(), -1.0, 1e-12);
  }
  // The other side, and from the sidewalk down onto the road (no face then).
  {
    const Eigen::Vector3d d = Eigen::Vector3d(0.0, -3.6, -1.73).normalized();
    const RayHit hit = castRay(scene, o, d, 100.0);
    ASSERT_TRUE(hit.hit);
    EXPECT_NEAR((o + hit.distance_m * d).y(), -3.5, 1e-12);
    const Eigen::Vector3d o2(0, 5.0, 1.0);
    const Eigen::Vector3d d2 = Eigen::Vector3d(0, -4.0, -1.0).normalized();
    const RayHit down = castRay(scene, o2, d2, 100.0);
    ASSERT_TRUE(down.hit);
    EXPECT_NEAR((o2 + down.distance_m * d2).z(), 0.0, 1e-12);
    EXPECT_EQ(labelClass(down.label), 40);
  }
}

TEST(SimGeometry, CylindersEllipsoidsAndTurnedBoxes) {
  const SceneSnapshot scene(
      GroundProfile(), {makeShape(ShapeKind::Cylinder, {5, 0, 1}, {0.5, 0.5, 1}, 0, makeLabel(80, 0)),
                        makeShape(ShapeKind::Ellipsoid, {5, 5, 2}, {1, 0.5, 2}, 0, makeLabel(70, 0)),
                        makeShape(ShapeKind::Box, {-10, 0, 1}, {2, 0.5, 1}, 0.5 * kPi, makeLabel(10, 3))});
  RayHit hit = castRay(scene, {0, 0, 1}, {1, 0, 0}, 100.0);
  EXPECT_NEAR(hit.distance_m, 4.5, 1e-12);
  EXPECT_EQ(labelClass(hit.label), 80);
  // Ellipsoid approached along y: semi-axis 0.5.
  hit = castRay(scene, {5, 0, 2}, {0, 1, 0}, 100.0);
  EXPECT_NEAR(hit.distance_m, 4.5, 1e-12);
  EXPECT_EQ(labelClass(hit.label), 70);
  // A box turned by 90 degrees shows its 0.5 m half width along x.
  hit = castRay(scene, {0, 0, 1}, {-1, 0, 0}, 100.0);
  EXPECT_NEAR(hit.distance_m, 9.5, 1e-9);
  EXPECT_EQ(hit.label, makeLabel(10, 3));
  // Over the cylinder's top (it is 2 m tall): on to the ground far away.
  hit = castRay(scene, {0, 0, 3}, Eigen::Vector3d(1, 0, -0.1).normalized(), 100.0);
  EXPECT_EQ(labelClass(hit.label), 72);
}

TEST(SimGeometry, ShapesAroundTheOriginAreNotHit) {
  const SceneSnapshot scene(GroundProfile(), {makeShape(ShapeKind::Box, {0, 0, 1}, {2, 2, 2}, 0, makeLabel(50, 0))});
  const RayHit hit = castRay(scene, {0, 0, 1}, Eigen::Vector3d(1, 0, -1).normalized(), 100.0);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(labelClass(hit.label), 72);
}

TEST(SimGeometry, SurfaceDistanceAndContainment) {
  const WorldShape box = makeShape(ShapeKind::Box, {1, 2, 1}, {2, 1, 1}, 0.3, 0);
  const WorldShape cyl = makeShape(ShapeKind::Cylinder, {0, 0, 1}, {0.5, 0.5, 1}, 0, 0);
  const WorldShape ell = makeShape(ShapeKind::Ellipsoid, {0, 0, 3}, {1, 2, 0.5}, 0.2, 0);
  EXPECT_TRUE(contains(box, {1, 2, 1}));
  EXPECT_FALSE(contains(box, {1, 2, 2.5}));
  EXPECT_NEAR(distanceToSurface(box, {1, 2, 2.5}), 0.5, 1e-12);
  EXPECT_NEAR(distanceToSurface(cyl, {2, 0, 1}), 1.5, 1e-12);
  EXPECT_NEAR(distanceToSurface(cyl, {0, 0, 1.5}), 0.5, 1e-12);
  // Points reached by rays lie on the surface.
  std::mt19937_64 gen(3);
  for (const WorldShape* s : {&box, &cyl, &ell}) {
    const SceneSnapshot scene(GroundProfile(), {*s});
    int hits = 0;
    for (int i = 0; i < 500; ++i) {
      const Eigen::Vector3d o(10.0 * std::cos(0.01 * i), 10.0 * std::sin(0.01 * i), 0.2 + 0.01 * i);
      const Eigen::Vector3d target = s->centre + 0.5 * Eigen::Vector3d(std::sin(i * 1.3), std::cos(i * 0.7), 0.0);
      const Eigen::Vector3d d = (target - o).normalized();
      double t;
      if (!intersectRay(*s, o, d, 100.0, t)) continue;
      ++hits;
      EXPECT_LT(distanceToSurface(*s, o + t * d), 1e-9);
      EXPECT_GT(surfaceNormal(*s, o + t * d).dot(d), -1.0 - 1e-9);
      EXPECT_LT(surfaceNormal(*s, o + t * d).dot(d), 0.0);  // seen from outside
    }
    EXPECT_GT(hits, 100);
  }
}

// The grid must change nothing: every ray gets what testing every shape gives.
TEST(SimGeometry, GridAgreesWithTestingEveryShape) {
  std::mt19937_64 gen(11);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(gen() >> 11) * 0x1.0p-53; };
  std::vector<WorldShape> shapes;
  for (int i = 0; i < 400; ++i) {
    const auto kind = static_cast<ShapeKind>(i % 3);
    const Eigen::Vector3d half(uniform(0.1, 6.0), uniform(0.1, 3.0), uniform(0.2, 4.0));
    shapes.push_back(makeShape(kind, {uniform(-80, 80), uniform(-30, 30), half.z() + uniform(0.0, 3.0)}, half,
                               uniform(-kPi, kPi), makeLabel(static_cast<uint16_t>(i % 50 + 1), static_cast<uint16_t>(i + 1))));
  }
  const GroundProfile ground = street();
  const SceneSnapshot scene(ground, shapes);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d o(uniform(-100, 100), uniform(-40, 40), uniform(0.5, 6.0));
    const Eigen::Vector3d d = direction(uniform(-kPi, kPi), uniform(-0.6, 0.3));
    const RayHit hit = scene.castRay(o, d, 120.0);
    // Reference: every shape, then the ground.
    double best = 120.0;
    uint32_t label = 0;
    bool any = false;
    for (const auto& s : shapes) {
      double t;
      if (intersectRay(s, o, d, best, t) && t < best) {
        best = t;
        label = s.label;
        any = true;
      }
    }
    const GroundHit g = ground.intersect(o, d, 120.0);
    if (g.hit && g.t <= best) {
      best = g.t;
      label = makeLabel(ground.bands()[g.band].class_id, 0);
      any = true;
    }
    ASSERT_EQ(hit.hit, any) << "ray " << i;
    if (!any) continue;
    ASSERT_NEAR(hit.distance_m, best, 1e-9) << "ray " << i;
    ASSERT_EQ(hit.label, label) << "ray " << i;
  }
}

TEST(SimGeometry, BadCrossSectionsAreRejected) {
  EXPECT_THROW(GroundProfile(std::vector<GroundBand>{}), std::invalid_argument);
  EXPECT_THROW(GroundProfile({GroundBand{1.0, 0, 40, 0.2f}, GroundBand{0.5, 0, 48, 0.2f}, GroundBand{}}),
               std::invalid_argument);
  EXPECT_THROW(makeCrossSection(0.0, {{0, 0, 72, 0.3f}, {-1.0, 0, 40, 0.2f}, {0, 0, 72, 0.3f}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace cndt::sim
