#pragma once
// A simulated world: the ground cross-section and every object on it, for
// all traversals of a scenario at once. Objects are either stuff (road
// furniture, buildings, vegetation: instance 0) or things (vehicles, people,
// cyclists: a unique instance id >= 1). Parked things may be present in some
// traversals and not others (they left or arrived in between); moving things
// belong to one traversal and follow a trajectory in its time.

#include <cstdint>
#include <optional>
#include <vector>

#include "cndt_octomap/sim/Ground.h"
#include "cndt_octomap/sim/Shape.h"
#include "cndt_octomap/sim/Trajectory.h"

namespace cndt::sim {

/// Bit i set: the object is present during traversal i (so a scenario holds
/// at most kMaxTraversals traversals).
using TraversalMask = uint32_t;
constexpr TraversalMask kAllTraversals = 0xFFFFFFFFu;
constexpr size_t kMaxTraversals = 32;
constexpr TraversalMask traversalBit(size_t traversal) {
  return static_cast<TraversalMask>(1u) << traversal;
}

struct SceneObject {
  uint16_t class_id = 0;     ///< SemanticKITTI class its points are labelled with
  uint16_t instance = 0;     ///< >= 1 for things, 0 for stuff
  std::vector<Shape> shapes; ///< object frame: x forward, origin on the ground
  Pose2 pose;                ///< world pose when it does not move
  std::optional<Trajectory> trajectory;  ///< moving objects: time of its traversal
  TraversalMask traversals = kAllTraversals;

  bool isThing() const { return instance != 0; }
  bool isMoving() const { return trajectory.has_value(); }
  bool presentIn(size_t traversal) const {
    return traversal < kMaxTraversals && (traversals & traversalBit(traversal)) != 0;
  }
  /// World pose at time t (s) of `traversal`; nullopt when absent then.
  std::optional<Pose2> poseAt(size_t traversal, double t) const;
  uint32_t label() const;
};

/// An oriented bounding box in the world: centre, size along the object's
/// x (length), y (width), z (height), heading about z.
struct ObjectBox {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< m
  double length = 0.0, width = 0.0, height = 0.0;    ///< m
  double yaw = 0.0;                                  ///< rad

  /// True when the world point lies inside the box, grown by margin_m on every side.
  bool contains(const Eigen::Vector3d& p, double margin_m = 0.0) const;
};

struct Scene {
  GroundProfile ground;
  std::vector<SceneObject> objects;
  size_t traversal_count = 1;

  /// The thing with this instance id, or nullptr.
  const SceneObject* findInstance(uint16_t instance) const;
  /// Height of the ground under (x, y): where objects stand.
  double groundHeight(double /*x*/, double y) const { return ground.heightAt(y); }
};

/// Bounding box of `object` at `pose` (its shapes' extent in its own frame).
ObjectBox objectBox(const SceneObject& object, const Pose2& pose, const Scene& scene);

/// The shapes of `object` at `pose`, in the world, labelled with its label.
void placeObject(const SceneObject& object, const Pose2& pose, const Scene& scene,
                 std::vector<WorldShape>& out);

}  // namespace cndt::sim
