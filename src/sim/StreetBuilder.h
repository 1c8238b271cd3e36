#pragma once
// Placement of street furniture, parked and moving things along a straight
// street that runs along the world x axis. Presets call these with their
// own cross-section and densities.

#include <cstdint>
#include <vector>

#include "Random.h"
#include "cndt_octomap/sim/Scene.h"

namespace cndt::sim {

/// Adds objects to a scene and hands out instance ids (1, 2, ... in order of creation).
class SceneBuilder {
 public:
  explicit SceneBuilder(Scene& scene) : scene_(scene) {}
  void addStuff(uint16_t class_id, std::vector<Shape> shapes, const Pose2& pose,
                TraversalMask traversals = kAllTraversals);
  /// A parked (non-moving) thing; returns its instance id.
  uint16_t addParked(uint16_t class_id, std::vector<Shape> shapes, const Pose2& pose,
                     TraversalMask traversals = kAllTraversals);
  /// A moving thing of one traversal; returns its instance id.
  uint16_t addMoving(uint16_t class_id, std::vector<Shape> shapes, Trajectory trajectory, size_t traversal);
  Scene& scene() { return scene_; }
  SceneObject& object(uint16_t instance);

 private:
  uint16_t nextInstance();
  Scene& scene_;
  uint16_t next_instance_ = 1;
};

// ---- static surroundings ---------------------------------------------------

struct BuildingRowStyle {
  double min_length_m = 10.0, max_length_m = 28.0;
  double min_gap_m = 0.0, max_gap_m = 9.0;      ///< between neighbours (some touch)
  double min_depth_m = 8.0, max_depth_m = 14.0;
  double min_height_m = 6.0, max_height_m = 22.0;
  double max_setback_m = 2.5;                   ///< behind the building line
  double fence_probability = 0.5;               ///< a fence closes a gap wider than 2 m
};
/// Buildings from x0 to x1 whose fronts stand on y_face; side = +1 puts
/// them toward +y (the street's left), -1 toward -y.
void addBuildingRow(SceneBuilder& b, Rng& rng, double x0, double x1, double y_face, int side,
                    const BuildingRowStyle& style = {});

/// Trees (trunk 71 under a crown 70) at y, spaced spacing_min..max apart.
void addTreeRow(SceneBuilder& b, Rng& rng, double x0, double x1, double y, double spacing_min,
                double spacing_max);
/// Hedges (vegetation) of random length along y with gaps.
void addHedges(SceneBuilder& b, Rng& rng, double x0, double x1, double y, double probability);
/// Street lights (pole 80) every `spacing` m at y, arms reaching toward the
/// road (side +1: the light stands on the left, its arm points to -y).
void addLampPosts(SceneBuilder& b, Rng& rng, double x0, double x1, double y, double spacing, int side);
/// Sign posts (pole 80) with plates (traffic-sign 81) facing traffic that
/// comes along `facing_yaw`'s opposite.
void addSigns(SceneBuilder& b, Rng& rng, double x0, double x1, double y, int count, double facing_yaw);

// ---- parked things ---------------------------------------------------------

enum class VehicleKind { Car, Van, Truck };
struct Vehicle {
  VehicleKind kind = VehicleKind::Car;
  double length = 4.5, width = 1.8, height = 1.5;  ///< m
  uint16_t staticClass() const;                    ///< car 10 or truck 18
  uint16_t movingClass() const;                    ///< moving-car 252 or moving-truck 258
  std::vector<Shape> shapes() const;
};
Vehicle randomVehicle(Rng& rng, double van_probability, double truck_probability);

struct ParkedRowSpec {
  double x0 = 0.0, x1 = 100.0;  ///< extent along the street
  double y = 0.0;               ///< centre line of the row
  double yaw = 0.0;             ///< heading of the parked vehicles: 0/pi parallel, +-pi/2 perpendicular
  double gap_min_m = 0.8, gap_max_m = 4.0;  ///< free space between neighbours
  double empty_probability = 0.2;           ///< a slot left free
  double van_probability = 0.1, truck_probability = 0.05;
  double yaw_jitter_rad = 0.03;
  double lateral_jitter_m = 0.15;
};
struct ParkedSlot {
  uint16_t instance = 0;        ///< 0 when the slot was left free
  double x = 0.0, y = 0.0;      ///< slot centre (y: the row's centre line)
  double yaw = 0.0;             ///< the row's heading
  double extent_m = 0.0;        ///< along the row
};
/// Fills a row; every slot (free ones too) is returned in order of x.
std::vector<ParkedSlot> addParkedRow(SceneBuilder& b, Rng& rng, const ParkedRowSpec& spec,
                                     TraversalMask traversals = kAllTraversals);

// ---- moving things -----------------------------------------------------------

enum class MoverKind { Vehicle, Cyclist };
struct StreamSpec {
  double lane_y = 0.0;
  int direction = 1;                ///< +1 drives toward +x
  double x_min = -100.0, x_max = 100.0;  ///< where things enter and leave the street
  double speed_mps = 10.0;
  double headway_min_m = 15.0, headway_max_m = 40.0;  ///< front to front
  double duration_s = 10.0;         ///< traversal length to cover
  MoverKind kind = MoverKind::Vehicle;
  double van_probability = 0.1, truck_probability = 0.08;
  /// Keep this stretch of the lane free at t = 0 (the ego's own lane).
  double clear_x0 = 0.0, clear_x1 = 0.0;
};
/// A lane of traffic at one speed (so nothing overtakes inside a lane).
/// Returns the instance ids added.
std::vector<uint16_t> addStream(SceneBuilder& b, Rng& rng, const StreamSpec& spec, size_t traversal);

/// Pedestrians walking along the band y0..y1 in both directions, each at a
/// speed that changes once (piecewise constant), over the whole traversal.
std::vector<uint16_t> addPedestrians(SceneBuilder& b, Rng& rng, int count, double x0, double x1, double y0,
                                     double y1, double duration_s, size_t traversal);

/// People standing and bicycles parked on a sidewalk band (static classes).
void addSidewalkClutter(SceneBuilder& b, Rng& rng, int people, int bicycles, double x0, double x1, double y0,
                        double y1);

}  // namespace cndt::sim
