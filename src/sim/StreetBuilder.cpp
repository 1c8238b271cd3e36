#include "StreetBuilder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ObjectModels.h"

namespace cndt::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// SemanticKITTI classes used here.
constexpr uint16_t kCar = 10, kBicycle = 11, kTruck = 18, kPerson = 30;
constexpr uint16_t kBuilding = 50, kFence = 51, kVegetation = 70, kTrunk = 71, kPole = 80, kSign = 81;
constexpr uint16_t kMovingCar = 252, kMovingBicyclist = 253, kMovingPerson = 254, kMovingTruck = 258;

}  // namespace

void SceneBuilder::addStuff(uint16_t class_id, std::vector<Shape> shapes, const Pose2& pose,
                            TraversalMask traversals) {
  SceneObject o;
  o.class_id = class_id;
  o.shapes = std::move(shapes);
  o.pose = pose;
  o.traversals = traversals;
  scene_.objects.push_back(std::move(o));
}

uint16_t SceneBuilder::nextInstance() {
  if (next_instance_ == std::numeric_limits<uint16_t>::max())
    throw std::length_error("scene holds more things than 16-bit instance ids can name");
  return next_instance_++;
}

uint16_t SceneBuilder::addParked(uint16_t class_id, std::vector<Shape> shapes, const Pose2& pose,
                                 TraversalMask traversals) {
  SceneObject o;
  o.class_id = class_id;
  o.instance = nextInstance();
  o.shapes = std::move(shapes);
  o.pose = pose;
  o.traversals = traversals;
  scene_.objects.push_back(std::move(o));
  return scene_.objects.back().instance;
}

uint16_t SceneBuilder::addMoving(uint16_t class_id, std::vector<Shape> shapes, Trajectory trajectory,
                                 size_t traversal) {
  SceneObject o;
  o.class_id = class_id;
  o.instance = nextInstance();
  o.shapes = std::move(shapes);
  o.pose = trajectory.clampedPoseAt(trajectory.startTime());
  o.trajectory = std::move(trajectory);
  o.traversals = traversalBit(traversal);
  scene_.objects.push_back(std::move(o));
  return scene_.objects.back().instance;
}

SceneObject& SceneBuilder::object(uint16_t instance) {
  for (auto& o : scene_.objects)
    if (o.instance == instance) return o;
  throw std::out_of_range("no object with instance " + std::to_string(instance));
}

// ---- static surroundings ---------------------------------------------------

void addBuildingRow(SceneBuilder& b, Rng& rng, double x0, double x1, double y_face, int side,
                    const BuildingRowStyle& style) {
  double x = x0;
  while (x < x1) {
    const double length = rng.uniform(style.min_length_m, style.max_length_m);
    const double depth = rng.uniform(style.min_depth_m, style.max_depth_m);
    const double height = rng.uniform(style.min_height_m, style.max_height_m);
    const double setback = rng.uniform(0.0, style.max_setback_m);
    const bool roof = rng.chance(0.3);
    const double cy = y_face + side * (setback + 0.5 * depth);
    b.addStuff(kBuilding, models::building(length, depth, height, roof), {x + 0.5 * length, cy, 0.0});
    x += length;
    // About a third of the buildings touch their neighbour.
    const double gap = rng.chance(0.35) ? 0.0 : rng.uniform(std::max(style.min_gap_m, 2.0), style.max_gap_m);
    if (gap > 2.0 && rng.chance(style.fence_probability)) {
      const double h = rng.uniform(1.2, 2.0);
      b.addStuff(kFence, models::fence(gap, h), {x + 0.5 * gap, y_face + side * 0.3, 0.0});
    }
    x += gap;
  }
}

void addTreeRow(SceneBuilder& b, Rng& rng, double x0, double x1, double y, double spacing_min,
                double spacing_max) {
  for (double x = x0 + rng.uniform(0.0, spacing_min); x < x1; x += rng.uniform(spacing_min, spacing_max)) {
    const double trunk_h = rng.uniform(1.8, 3.2);
    const double radius = rng.uniform(1.4, 3.0);
    const double half_h = radius * rng.uniform(0.8, 1.2);
    const Pose2 pose{x + rng.uniform(-0.3, 0.3), y + rng.uniform(-0.2, 0.2), 0.0};
    // The trunk reaches into the crown, as real ones do.
    b.addStuff(kTrunk, models::trunk(rng.uniform(0.12, 0.25), trunk_h + 0.6 * half_h), pose);
    b.addStuff(kVegetation, models::crown(radius, half_h, trunk_h + 0.85 * half_h), pose);
  }
}

void addHedges(SceneBuilder& b, Rng& rng, double x0, double x1, double y, double probability) {
  double x = x0;
  while (x < x1) {
    const double length = rng.uniform(3.0, 12.0);
    if (rng.chance(probability))
      b.addStuff(kVegetation, models::hedge(length, rng.uniform(0.7, 1.3), rng.uniform(0.7, 1.6)),
                 {x + 0.5 * length, y, 0.0});
    x += length + rng.uniform(1.0, 8.0);
  }
}

void addLampPosts(SceneBuilder& b, Rng& rng, double x0, double x1, double y, double spacing, int side) {
  const double yaw = side > 0 ? -0.5 * kPi : 0.5 * kPi;
  for (double x = x0 + rng.uniform(0.0, spacing); x < x1; x += spacing * rng.uniform(0.9, 1.1))
    b.addStuff(kPole, models::lampPost(rng.uniform(6.0, 8.5)), {x, y, yaw});
}

void addSigns(SceneBuilder& b, Rng& rng, double x0, double x1, double y, int count, double facing_yaw) {
  for (int i = 0; i < count; ++i) {
    const Pose2 pose{rng.uniform(x0, x1), y, facing_yaw};
    b.addStuff(kPole, models::signPost(), pose);
    b.addStuff(kSign, models::signPlate(), pose);
  }
}

// ---- parked things ---------------------------------------------------------

uint16_t Vehicle::staticClass() const { return kind == VehicleKind::Truck ? kTruck : kCar; }
uint16_t Vehicle::movingClass() const { return kind == VehicleKind::Truck ? kMovingTruck : kMovingCar; }

std::vector<Shape> Vehicle::shapes() const {
  switch (kind) {
    case VehicleKind::Car: return models::car(length, width, height);
    case VehicleKind::Van: return models::van(length, width, height);
    case VehicleKind::Truck: return models::truck(length, width, height);
  }
  return {};
}

Vehicle randomVehicle(Rng& rng, double van_probability, double truck_probability) {
  Vehicle v;
  const double u = rng.uniform();
  if (u < truck_probability) {
    v.kind = VehicleKind::Truck;
    v.length = rng.uniform(6.5, 9.0);
    v.width = rng.uniform(2.3, 2.5);
    v.height = rng.uniform(3.0, 3.6);
  } else if (u < truck_probability + van_probability) {
    v.kind = VehicleKind::Van;
    v.length = rng.uniform(4.8, 5.5);
    v.width = rng.uniform(1.9, 2.05);
    v.height = rng.uniform(1.9, 2.5);
  } else {
    v.kind = VehicleKind::Car;
    v.length = rng.uniform(4.0, 4.8);
    v.width = rng.uniform(1.7, 1.9);
    v.height = rng.uniform(1.4, 1.6);
  }
  return v;
}

std::vector<ParkedSlot> addParkedRow(SceneBuilder& b, Rng& rng, const ParkedRowSpec& spec,
                                     TraversalMask traversals) {
  std::vector<ParkedSlot> slots;
  const double along_x = std::abs(std::cos(spec.yaw)), along_y = std::abs(std::sin(spec.yaw));
  double x = spec.x0;
  for (;;) {
    const Vehicle v = randomVehicle(rng, spec.van_probability, spec.truck_probability);
    const double extent = v.length * along_x + v.width * along_y;
    if (x + extent > spec.x1) break;
    ParkedSlot slot;
    slot.x = x + 0.5 * extent;
    slot.y = spec.y;
    slot.yaw = spec.yaw;
    slot.extent_m = extent;
    const double yaw = spec.yaw + rng.uniform(-spec.yaw_jitter_rad, spec.yaw_jitter_rad);
    const double y = spec.y + rng.uniform(-spec.lateral_jitter_m, spec.lateral_jitter_m);
    if (!rng.chance(spec.empty_probability))
      slot.instance = b.addParked(v.staticClass(), v.shapes(), {slot.x, y, yaw}, traversals);
    slots.push_back(slot);
    x += extent + rng.uniform(spec.gap_min_m, spec.gap_max_m);
  }
  return slots;
}

// ---- moving things -----------------------------------------------------------

std::vector<uint16_t> addStream(SceneBuilder& b, Rng& rng, const StreamSpec& spec, size_t traversal) {
  std::vector<uint16_t> ids;
  const double entry = spec.direction > 0 ? spec.x_min : spec.x_max;
  const double exit = spec.direction > 0 ? spec.x_max : spec.x_min;
  const double street = std::abs(exit - entry);
  // Things already on the street at t = 0 and those entering before the
  // traversal ends: positions at t = 0 from exit back to before the entry.
  // s = distance travelled from the entry at t = 0 (negative: not entered yet).
  double s = street - rng.uniform(0.0, spec.headway_max_m);
  const double s_last = -spec.speed_mps * spec.duration_s;
  for (; s > s_last; s -= rng.uniform(spec.headway_min_m, spec.headway_max_m)) {
    const double x_at_0 = entry + spec.direction * s;
    if (spec.clear_x1 > spec.clear_x0 && x_at_0 > spec.clear_x0 && x_at_0 < spec.clear_x1) continue;
    const double start_time = -s / spec.speed_mps;
    Trajectory path = Trajectory::constantSpeed({{entry, spec.lane_y}, {exit, spec.lane_y}}, spec.speed_mps,
                                                start_time);
    if (spec.kind == MoverKind::Cyclist) {
      ids.push_back(b.addMoving(kMovingBicyclist, models::cyclist(), std::move(path), traversal));
    } else {
      const Vehicle v = randomVehicle(rng, spec.van_probability, spec.truck_probability);
      ids.push_back(b.addMoving(v.movingClass(), v.shapes(), std::move(path), traversal));
    }
  }
  return ids;
}

std::vector<uint16_t> addPedestrians(SceneBuilder& b, Rng& rng, int count, double x0, double x1, double y0,
                                     double y1, double duration_s, size_t traversal) {
  std::vector<uint16_t> ids;
  for (int i = 0; i < count; ++i) {
    const int dir = rng.chance(0.5) ? 1 : -1;
    const double y = rng.uniform(y0 + 0.4, y1 - 0.4);
    const double v1 = rng.uniform(1.0, 1.7), v2 = rng.uniform(1.0, 1.7);
    // One change of pace at a random moment; the walk covers the traversal
    // with a second to spare at both ends.
    const double t_change = rng.uniform(0.0, duration_s);
    const double len1 = v1 * (t_change + 1.0), len2 = v2 * (duration_s - t_change + 1.0);
    const double xs = rng.uniform(x0, x1);
    const Eigen::Vector2d a(xs, y), m(xs + dir * len1, y), e(xs + dir * (len1 + len2), y);
    Trajectory path({a, m, e}, {v1, v2}, -1.0);
    ids.push_back(b.addMoving(kMovingPerson, models::person(rng.uniform(1.55, 1.9)), std::move(path), traversal));
  }
  return ids;
}

void addSidewalkClutter(SceneBuilder& b, Rng& rng, int people, int bicycles, double x0, double x1, double y0,
                        double y1) {
  for (int i = 0; i < people; ++i)
    b.addParked(kPerson, models::person(rng.uniform(1.55, 1.9)),
                {rng.uniform(x0, x1), rng.uniform(y0 + 0.4, y1 - 0.4), rng.uniform(-kPi, kPi)});
  for (int i = 0; i < bicycles; ++i)
    b.addParked(kBicycle, models::bicycle(), {rng.uniform(x0, x1), rng.uniform(y0 + 0.3, y1 - 0.3), rng.uniform(-kPi, kPi)});
}

}  // namespace cndt::sim
