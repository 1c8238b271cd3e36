// The parking-lot preset: the paper's failure mode. Four rows of cars parked
// side by side 0.5-0.8 m apart (neighbouring cells of a 0.6 m map, one
// cluster if clustered by class alone), driven past twice along the aisle;
// in 01 exactly one car of the row next to the aisle has left.
#include <algorithm>
#include <cmath>

#include "ObjectModels.h"
#include "Presets.h"
#include "Random.h"
#include "StreetBuilder.h"
#include "StreetLayout.h"

namespace cndt::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint16_t kParking = 44, kSidewalk = 48, kTerrain = 72, kCar = 10;

constexpr double kLotHalfWidth = 16.0;   ///< parking surface spans |y| < 16 m
constexpr double kSidewalkWidth = 3.0;
constexpr double kAisleHalf = 3.0;       ///< the driven aisle spans |y| < 3 m
constexpr double kRowDepth = 5.0;        ///< each row of perpendicular cars
constexpr double kEgoSpeed = 5.0;        ///< m/s
constexpr double kEgoY = -1.2;

}  // namespace

Scenario makeParkingLotScenario(uint64_t seed, size_t scans) {
  if (scans == 0) scans = 100;
  Scenario sc;
  sc.preset = "parking-lot";
  sc.seed = seed;
  sc.scene.traversal_count = 2;
  Rng root(seed);
  Rng rng_surroundings = root.fork(1), rng_parked = root.fork(2);

  const double duration = static_cast<double>(scans) / sc.lidar.rate_hz;
  const double route = kEgoSpeed * duration;
  const double lot_x0 = -15.0, lot_x1 = std::max(40.0, route + 15.0);

  const std::vector<BandSpec> bands{{0.0, 0.15, kTerrain, 0.3f},
                                    {kSidewalkWidth, 0.15, kSidewalk, 0.35f},
                                    {2.0 * kLotHalfWidth, 0.0, kParking, 0.25f},
                                    {kSidewalkWidth, 0.15, kSidewalk, 0.35f},
                                    {0.0, 0.15, kTerrain, 0.3f}};
  sc.scene.ground = makeCrossSection(-kLotHalfWidth - kSidewalkWidth, bands,
                                     {{-kAisleHalf, 0.12, false}, {kAisleHalf, 0.12, false}});
  SceneBuilder b(sc.scene);

  // Around the lot: lights along its edges, trees and buildings beyond.
  StreetLayout edges;
  edges.ground = sc.scene.ground;
  edges.kerb_right_y = -kLotHalfWidth;
  edges.kerb_left_y = kLotHalfWidth;
  edges.sidewalk_right_outer_y = -kLotHalfWidth - kSidewalkWidth;
  edges.sidewalk_left_outer_y = kLotHalfWidth + kSidewalkWidth;
  SurroundingsStyle style;
  style.signs_per_100m = 1;
  addSurroundings(b, rng_surroundings, edges, lot_x0 - 40.0, lot_x1 + 40.0, style);

  // Rows, nose to the aisle: S1 and N1 face it, S2 and N2 stand back to back with them.
  struct Row {
    double y, yaw;
  };
  const Row rows[] = {{-(kAisleHalf + 0.5 * kRowDepth), 0.5 * kPi},
                      {-(kAisleHalf + 1.5 * kRowDepth), -0.5 * kPi},
                      {kAisleHalf + 0.5 * kRowDepth, -0.5 * kPi},
                      {kAisleHalf + 1.5 * kRowDepth, 0.5 * kPi}};
  std::vector<ParkedSlot> row_n1;
  for (const Row& r : rows) {
    ParkedRowSpec spec;
    spec.x0 = lot_x0;
    spec.x1 = lot_x1;
    spec.y = r.y;
    spec.yaw = r.yaw;
    spec.gap_min_m = 0.5;
    spec.gap_max_m = 0.8;
    spec.empty_probability = 0.06;
    spec.van_probability = 0.1;
    spec.truck_probability = 0.0;  // one class: car (vans are labelled car too)
    spec.lateral_jitter_m = 0.2;
    spec.yaw_jitter_rad = 0.02;
    auto slots = addParkedRow(b, rng_parked, spec);
    if (r.y == kAisleHalf + 0.5 * kRowDepth) row_n1 = std::move(slots);
  }

  // The car that leaves: the one of row N1 nearest the middle of the route,
  // with both neighbours parked (a missing neighbour is filled in).
  const double middle = 0.5 * route;
  size_t best = 1;
  for (size_t i = 1; i + 1 < row_n1.size(); ++i)
    if (std::abs(row_n1[i].x - middle) < std::abs(row_n1[best].x - middle)) best = i;
  for (size_t i : {best - 1, best, best + 1}) {
    ParkedSlot& s = row_n1[i];
    if (s.instance != 0) continue;
    // Fits its slot: perpendicular, so the car's width is the slot's extent.
    s.instance = b.addParked(kCar, models::car(4.5, std::min(1.85, s.extent_m), 1.5), {s.x, s.y, s.yaw});
  }
  b.object(row_n1[best].instance).traversals = traversalBit(0);

  sc.traversals.push_back(straightTraversal("00", -5.0, kEgoY, kEgoSpeed, scans, sc.lidar.rate_hz));
  sc.traversals.push_back(straightTraversal("01", -5.0, kEgoY + 0.4, kEgoSpeed, scans, sc.lidar.rate_hz));
  return sc;
}

}  // namespace cndt::sim
