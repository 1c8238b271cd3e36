// The street presets: tiny, high-dynamic, low-dynamic.
#include <cmath>

#include "ObjectModels.h"
#include "Presets.h"
#include "Random.h"
#include "StreetBuilder.h"
#include "StreetLayout.h"

namespace cndt::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint16_t kCar = 10, kMovingCar = 252;

/// Independent generators per part of the scene, taken before any part
/// draws, so that tuning one part leaves the others as they were.
struct PresetRngs {
  explicit PresetRngs(uint64_t seed)
      : root(seed), surroundings(root.fork(1)), parked(root.fork(2)), traffic(root.fork(3)), people(root.fork(4)) {}
  Rng root, surroundings, parked, traffic, people;
};

}  // namespace

std::string sequenceName(size_t traversal) {
  const std::string digits = std::to_string(traversal);
  return digits.size() < 2 ? "0" + digits : digits;
}

Traversal straightTraversal(const std::string& sequence, double x_start, double lane_y, double speed_mps,
                            size_t scans, double rate_hz) {
  Traversal t;
  t.sequence = sequence;
  t.scans = scans;
  // A little longer than the scans need, so the last scan is on the route.
  const double length = speed_mps * (static_cast<double>(scans) / rate_hz + 1.0);
  t.ego = Trajectory::constantSpeed({{x_start, lane_y}, {x_start + length, lane_y}}, speed_mps);
  return t;
}

Scenario makeTinyScenario(uint64_t seed, size_t scans) {
  if (scans == 0) scans = 10;
  Scenario sc;
  sc.preset = "tiny";
  sc.seed = seed;
  sc.lidar.beams = 16;
  sc.lidar.azimuth_steps = 360;
  PresetRngs rng(seed);

  const double ego_speed = 8.0;
  const double duration = static_cast<double>(scans) / sc.lidar.rate_hz;
  const double route = ego_speed * duration;
  const double x0 = -30.0, x1 = route + 50.0;

  StreetSpec spec;
  spec.parking_left = false;
  spec.sidewalk_width_m = 2.5;
  const StreetLayout layout = makeStreetLayout(spec);
  sc.scene.ground = layout.ground;
  SceneBuilder b(sc.scene);

  SurroundingsStyle style;
  style.buildings.min_length_m = 12.0;
  style.buildings.max_length_m = 20.0;
  style.buildings.max_height_m = 12.0;
  style.tree_spacing_min_m = 25.0;
  style.tree_spacing_max_m = 40.0;
  style.lamp_spacing_m = 40.0;
  style.signs_per_100m = 0;
  style.hedge_probability = 0.0;
  addSurroundings(b, rng.surroundings, layout, x0, x1, style);

  // One parked car ahead on the right, one car coming the other way, one
  // pedestrian on the left sidewalk.
  const double parked_x = rng.parked.uniform(12.0, 18.0);
  b.addParked(kCar, models::car(4.5, 1.8, 1.5), {parked_x, layout.parking_right_y, 0.0});
  const double oncoming_speed = 10.0;
  const double oncoming_x_at_0 = rng.traffic.uniform(35.0, 42.0);
  const double entry = x1 + 20.0;
  b.addMoving(kMovingCar, models::car(4.5, 1.8, 1.5),
              Trajectory::constantSpeed({{entry, layout.backwardLane(0)}, {x0 - 20.0, layout.backwardLane(0)}},
                                        oncoming_speed, -(entry - oncoming_x_at_0) / oncoming_speed),
              0);
  addPedestrians(b, rng.people, 1, 5.0, 25.0, layout.kerb_left_y, layout.sidewalk_left_outer_y, duration, 0);

  sc.traversals.push_back(straightTraversal("00", 0.0, layout.forwardLane(0), ego_speed, scans, sc.lidar.rate_hz));
  return sc;
}

Scenario makeHighDynamicScenario(uint64_t seed, size_t scans) {
  if (scans == 0) scans = 120;
  Scenario sc;
  sc.preset = "high-dynamic";
  sc.seed = seed;
  PresetRngs rng(seed);

  const double ego_speed = 8.0;
  const double duration = static_cast<double>(scans) / sc.lidar.rate_hz;
  const double route = ego_speed * duration;
  const double x0 = -90.0, x1 = route + 90.0;

  StreetSpec spec;
  spec.lanes_per_direction = 2;
  spec.bike_lane_width_m = 1.6;
  spec.sidewalk_width_m = 3.5;
  const StreetLayout layout = makeStreetLayout(spec);
  sc.scene.ground = layout.ground;
  SceneBuilder b(sc.scene);
  addSurroundings(b, rng.surroundings, layout, x0, x1);

  // Sparse parking: most of the street is taken by traffic.
  for (double y : {layout.parking_right_y, layout.parking_left_y}) {
    ParkedRowSpec row;
    row.x0 = x0;
    row.x1 = x1;
    row.y = y;
    row.yaw = y < 0.0 ? 0.0 : kPi;
    row.empty_probability = 0.55;
    addParkedRow(b, rng.parked, row);
  }

  // Traffic in all four lanes: the ego's lane moves at its speed (so nothing
  // drives through it), the others overtake or come the other way.
  const double ego_lane = layout.forwardLane(1);
  struct Lane {
    double y;
    int direction;
    double speed;
  };
  const Lane lanes[] = {{ego_lane, 1, ego_speed},
                        {layout.forwardLane(0), 1, 12.5},
                        {layout.backwardLane(0), -1, 12.0},
                        {layout.backwardLane(1), -1, 10.0}};
  for (const Lane& lane : lanes) {
    StreamSpec s;
    s.lane_y = lane.y;
    s.direction = lane.direction;
    s.x_min = x0 - 30.0;
    s.x_max = x1 + 30.0;
    s.speed_mps = lane.speed;
    s.headway_min_m = 16.0;
    s.headway_max_m = 34.0;
    s.duration_s = duration;
    if (lane.y == ego_lane) {
      s.clear_x0 = -14.0;
      s.clear_x1 = 14.0;
    }
    addStream(b, rng.traffic, s, 0);
  }
  for (int side : {-1, 1}) {
    StreamSpec s;
    s.lane_y = side < 0 ? layout.bike_right_y : layout.bike_left_y;
    s.direction = side < 0 ? 1 : -1;
    s.x_min = x0 - 30.0;
    s.x_max = x1 + 30.0;
    s.speed_mps = side < 0 ? 5.0 : 4.5;
    s.headway_min_m = 20.0;
    s.headway_max_m = 60.0;
    s.duration_s = duration;
    s.kind = MoverKind::Cyclist;
    addStream(b, rng.traffic, s, 0);
  }
  const int walkers = static_cast<int>((x1 - x0) / 9.0);
  addPedestrians(b, rng.people, walkers, x0, x1, layout.sidewalk_right_outer_y, layout.kerb_right_y, duration, 0);
  addPedestrians(b, rng.people, walkers, x0, x1, layout.kerb_left_y, layout.sidewalk_left_outer_y, duration, 0);

  sc.traversals.push_back(straightTraversal("00", 0.0, ego_lane, ego_speed, scans, sc.lidar.rate_hz));
  return sc;
}

Scenario makeLowDynamicScenario(uint64_t seed, size_t scans) {
  if (scans == 0) scans = 120;
  Scenario sc;
  sc.preset = "low-dynamic";
  sc.seed = seed;
  PresetRngs rng(seed);

  const double ego_speed = 7.0;
  const double duration = static_cast<double>(scans) / sc.lidar.rate_hz;
  const double route = ego_speed * duration;
  const double x0 = -80.0, x1 = route + 80.0;

  StreetSpec spec;
  const StreetLayout layout = makeStreetLayout(spec);
  sc.scene.ground = layout.ground;
  SceneBuilder b(sc.scene);
  addSurroundings(b, rng.surroundings, layout, x0, x1);

  // Both sides lined with parked cars, vans and the odd truck.
  for (double y : {layout.parking_right_y, layout.parking_left_y}) {
    ParkedRowSpec row;
    row.x0 = x0;
    row.x1 = x1;
    row.y = y;
    row.yaw = y < 0.0 ? 0.0 : kPi;
    row.gap_min_m = 0.6;
    row.gap_max_m = 2.5;
    row.empty_probability = 0.08;
    row.van_probability = 0.15;
    row.truck_probability = 0.06;
    addParkedRow(b, rng.parked, row);
  }
  addSidewalkClutter(b, rng.parked, 2, 2, x0, x1, layout.sidewalk_right_outer_y, layout.kerb_right_y);
  addSidewalkClutter(b, rng.parked, 1, 2, x0, x1, layout.kerb_left_y, layout.sidewalk_left_outer_y);

  // A few moving things: sparse oncoming traffic, a car ahead in the ego's
  // lane, a cyclist keeping to the edge of the other lane, a few walkers.
  StreamSpec oncoming;
  oncoming.lane_y = layout.backwardLane(0) - 0.3;
  oncoming.direction = -1;
  oncoming.x_min = x0 - 30.0;
  oncoming.x_max = x1 + 30.0;
  oncoming.speed_mps = 9.0;
  oncoming.headway_min_m = 90.0;
  oncoming.headway_max_m = 160.0;
  oncoming.duration_s = duration;
  addStream(b, rng.traffic, oncoming, 0);

  StreamSpec ahead = oncoming;
  ahead.lane_y = layout.forwardLane(0);
  ahead.direction = 1;
  ahead.speed_mps = ego_speed;
  ahead.headway_min_m = 60.0;
  ahead.headway_max_m = 120.0;
  ahead.clear_x0 = -20.0;
  ahead.clear_x1 = 20.0;
  addStream(b, rng.traffic, ahead, 0);

  StreamSpec bikes = oncoming;
  bikes.lane_y = layout.backwardLane(0) + 1.35;
  bikes.speed_mps = 5.0;
  bikes.headway_min_m = 120.0;
  bikes.headway_max_m = 200.0;
  bikes.kind = MoverKind::Cyclist;
  addStream(b, rng.traffic, bikes, 0);

  addPedestrians(b, rng.people, 2, 0.0, route, layout.sidewalk_right_outer_y, layout.kerb_right_y, duration, 0);
  addPedestrians(b, rng.people, 2, 0.0, route, layout.kerb_left_y, layout.sidewalk_left_outer_y, duration, 0);

  sc.traversals.push_back(
      straightTraversal("00", 0.0, layout.forwardLane(0), ego_speed, scans, sc.lidar.rate_hz));
  return sc;
}

}  // namespace cndt::sim
