// The lifelong preset: a boulevard driven twice, with parked cars that
// leave and arrive in between.
//
// Cross-section (y, m): sidewalk | parking R | lane R (+x) | median rows B, A
// (parking) | lane L (-x) | parking L | sidewalk. Traversal 00 drives out on
// lane R, turns through the median opening at the far end and comes back on
// lane L, so it sees the median from both sides. Traversal 01 drives lane R
// only. Car C, parked in median row A, leaves before 01; truck T, which
// stays, stands beside it in row B, between C's former place and lane R:
// 00 saw C from lane L, 01 sees its former place only around T's ends.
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
constexpr uint16_t kRoad = 40, kParking = 44, kSidewalk = 48, kTerrain = 72;
constexpr uint16_t kCar = 10, kTruck = 18;

constexpr double kLane = 3.5, kParkingWidth = 2.3, kSidewalkWidth = 3.0, kKerb = 0.15;
constexpr double kMedianHalf = kParkingWidth;  // rows B (y < 0) and A (y > 0)
constexpr double kLaneRY = -(kMedianHalf + 0.5 * kLane);
constexpr double kLaneLY = kMedianHalf + 0.5 * kLane;
constexpr double kParkingRY = -(kMedianHalf + kLane + 0.5 * kParkingWidth);
constexpr double kParkingLY = -kParkingRY;
constexpr double kKerbY = kMedianHalf + kLane + kParkingWidth;  // |y| of both kerbs
constexpr double kRowBY = -0.5 * kParkingWidth, kRowAY = 0.5 * kParkingWidth;

constexpr double kEgoSpeedStraight = 10.0;  ///< m/s, traversal 00
constexpr double kEgoSpeedTurn = 5.0;       ///< m/s, through the U-turn
constexpr double kEgoStartX = -5.0;

GroundProfile boulevardGround() {
  const std::vector<BandSpec> bands{
      {0.0, kKerb, kTerrain, 0.3f},          {kSidewalkWidth, kKerb, kSidewalk, 0.35f},
      {kParkingWidth, 0.0, kParking, 0.27f}, {kLane, 0.0, kRoad, 0.22f},
      {2.0 * kMedianHalf, 0.0, kParking, 0.27f}, {kLane, 0.0, kRoad, 0.22f},
      {kParkingWidth, 0.0, kParking, 0.27f}, {kSidewalkWidth, kKerb, kSidewalk, 0.35f},
      {0.0, kKerb, kTerrain, 0.3f}};
  std::vector<LaneMarking> marks{{-kMedianHalf, 0.12, false}, {kMedianHalf, 0.12, false},
                                 {-(kMedianHalf + kLane), 0.12, false}, {kMedianHalf + kLane, 0.12, false}};
  return makeCrossSection(-kKerbY - kSidewalkWidth, bands, std::move(marks));
}

/// Traversal 00: out on lane R, a U-turn around (turn_x, 0), back on lane L.
Trajectory outAndBack(double turn_x) {
  std::vector<Eigen::Vector2d> pts{{kEgoStartX, kLaneRY}, {turn_x, kLaneRY}};
  appendArc(pts, {turn_x, 0.0}, -kLaneRY, -0.5 * kPi, 0.5 * kPi, 0.5);
  // Home straight, past the start so that the last scans stay on it.
  pts.emplace_back(kEgoStartX - 40.0, kLaneLY);
  std::vector<double> speeds(pts.size() - 1, kEgoSpeedTurn);
  speeds.front() = kEgoSpeedStraight;
  speeds.back() = kEgoSpeedStraight;
  return Trajectory(std::move(pts), std::move(speeds));
}

/// Picks about `fraction` of the filled slots within [x0, x1] (at least
/// `at_least`) and returns their instances.
std::vector<uint16_t> pickParked(Rng& rng, const std::vector<ParkedSlot>& slots, double x0, double x1,
                                 double fraction, size_t at_least) {
  std::vector<uint16_t> candidates;
  for (const auto& s : slots)
    if (s.instance != 0 && s.x > x0 && s.x < x1) candidates.push_back(s.instance);
  // Fisher-Yates with our own generator (std::shuffle's use of it is unspecified).
  for (size_t i = candidates.size(); i > 1; --i)
    std::swap(candidates[i - 1], candidates[static_cast<size_t>(rng.uniformInt(0, static_cast<int>(i) - 1))]);
  const size_t n = std::min(candidates.size(),
                            std::max(at_least, static_cast<size_t>(std::lround(fraction * candidates.size()))));
  candidates.resize(n);
  return candidates;
}

}  // namespace

Scenario makeLifelongScenario(uint64_t seed, size_t scans) {
  if (scans == 0) scans = 120;
  Scenario sc;
  sc.preset = "lifelong";
  sc.seed = seed;
  sc.scene.traversal_count = 2;
  Rng root(seed);
  Rng rng_surroundings = root.fork(1), rng_parked = root.fork(2), rng_change = root.fork(3),
      rng_people = root.fork(4);

  // Size the loop so that traversal 00 completes it in `scans` scans.
  const double duration = static_cast<double>(scans) / sc.lidar.rate_hz;
  const double turn_time = kPi * (-kLaneRY) / kEgoSpeedTurn;
  const double turn_x = std::max(30.0, kEgoStartX + 0.5 * (duration - turn_time) * kEgoSpeedStraight);
  const double median_end = turn_x - 4.0;
  const double x0 = -80.0, x1 = turn_x + 80.0;

  sc.scene.ground = boulevardGround();
  SceneBuilder b(sc.scene);

  // Surroundings as on an ordinary street with the same kerbs.
  StreetLayout outer;
  outer.ground = sc.scene.ground;
  outer.kerb_right_y = -kKerbY;
  outer.kerb_left_y = kKerbY;
  outer.sidewalk_right_outer_y = -kKerbY - kSidewalkWidth;
  outer.sidewalk_left_outer_y = kKerbY + kSidewalkWidth;
  addSurroundings(b, rng_surroundings, outer, x0, x1);
  addSidewalkClutter(b, rng_parked, 1, 2, x0, x1, -kKerbY - kSidewalkWidth, -kKerbY);

  // The scene of the occlusion, half-way along the median: C (leaves) in
  // row A between two vehicles that stay, truck T (stays) in row B beside it.
  const double xc = std::clamp(0.5 * turn_x, 14.0, median_end - 10.0);
  const double truck_len = 8.6;
  const double window = 0.5 * truck_len + 1.2;
  b.addParked(kCar, models::car(4.6, 1.85, 1.5), {xc, kRowAY, kPi}, traversalBit(0));
  b.addParked(kTruck, models::truck(truck_len, 2.45, 3.4), {xc, kRowBY, 0.0});
  b.addParked(kCar, models::van(5.2, 2.0, 2.3), {xc - 2.3 - 1.0 - 2.6, kRowAY, kPi});
  b.addParked(kCar, models::car(4.4, 1.8, 1.5), {xc + 2.3 + 1.0 + 2.2, kRowAY, kPi});

  // Parked rows; the median rows leave room for C's group and the U-turn.
  std::vector<ParkedSlot> slots;
  auto fill = [&](double from, double to, double y, double yaw) {
    if (to - from < 5.0) return;
    ParkedRowSpec row;
    row.x0 = from;
    row.x1 = to;
    row.y = y;
    row.yaw = yaw;
    row.gap_min_m = 0.8;
    row.gap_max_m = 3.0;
    row.empty_probability = 0.2;
    row.van_probability = 0.15;
    row.truck_probability = 0.05;
    const auto added = addParkedRow(b, rng_parked, row);
    slots.insert(slots.end(), added.begin(), added.end());
  };
  fill(x0, x1, kParkingRY, 0.0);
  fill(x0, x1, kParkingLY, kPi);
  fill(x0 + 20.0, xc - window - 0.5, kRowBY, 0.0);
  fill(xc + window + 0.5, median_end, kRowBY, 0.0);
  fill(x0 + 20.0, xc - 2.3 - 1.0 - 5.2 - 1.0, kRowAY, kPi);
  fill(xc + 2.3 + 1.0 + 4.4 + 1.0, median_end, kRowAY, kPi);

  // Between the traversals: about a fifth of the cars along the route leave
  // (C among them) and about half of the free slots there fill up.
  for (uint16_t id : pickParked(rng_change, slots, 0.0, turn_x, 0.2, 2)) b.object(id).traversals = traversalBit(0);
  size_t arrivals = 0;
  for (const auto& s : slots) {
    if (s.instance != 0 || s.x < 0.0 || s.x > turn_x) continue;
    if (arrivals > 0 && !rng_change.chance(0.5)) continue;
    // A car that fits the free slot (they are all parallel rows here).
    const double length = std::min(rng_change.uniform(4.0, 4.8), s.extent_m);
    b.addParked(kCar, models::car(length, 1.8, rng_change.uniform(1.4, 1.6)),
                {s.x, s.y + rng_change.uniform(-0.1, 0.1), s.yaw}, traversalBit(1));
    ++arrivals;
  }
  // No free slot along the route: one of the parked cars there arrives
  // instead (it was not there in 00).
  if (arrivals == 0) {
    for (uint16_t id : pickParked(rng_change, slots, 0.0, turn_x, 1.0, 1)) {
      SceneObject& o = b.object(id);
      if (o.traversals != kAllTraversals) continue;
      o.traversals = traversalBit(1);
      break;
    }
  }

  // Few moving things: two walkers per traversal.
  for (size_t t = 0; t < 2; ++t) {
    addPedestrians(b, rng_people, 1, 0.0, turn_x, -kKerbY - kSidewalkWidth, -kKerbY, duration, t);
    addPedestrians(b, rng_people, 1, 0.0, turn_x, kKerbY, kKerbY + kSidewalkWidth, duration, t);
  }

  Traversal first;
  first.sequence = "00";
  first.scans = scans;
  first.ego = outAndBack(turn_x);
  sc.traversals.push_back(std::move(first));
  // Traversal 01 drives lane R only, past the far end of the median.
  const double speed_01 = (turn_x + 15.0 - kEgoStartX) / duration;
  sc.traversals.push_back(straightTraversal("01", kEgoStartX, kLaneRY, speed_01, scans, sc.lidar.rate_hz));
  return sc;
}

}  // namespace cndt::sim
