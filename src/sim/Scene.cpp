#include "cndt_octomap/sim/Scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt::sim {

std::optional<Pose2> SceneObject::poseAt(size_t traversal, double t) const {
  if (!presentIn(traversal)) return std::nullopt;
  if (trajectory) return trajectory->poseAt(t);
  return pose;
}

uint32_t SceneObject::label() const { return makeLabel(class_id, instance); }

bool ObjectBox::contains(const Eigen::Vector3d& p, double margin_m) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Eigen::Vector3d d = p - centre;
  const double lx = c * d.x() + s * d.y();
  const double ly = -s * d.x() + c * d.y();
  return std::abs(lx) <= 0.5 * length + margin_m && std::abs(ly) <= 0.5 * width + margin_m &&
         std::abs(d.z()) <= 0.5 * height + margin_m;
}

const SceneObject* Scene::findInstance(uint16_t instance) const {
  if (instance == 0) return nullptr;
  for (const auto& o : objects)
    if (o.instance == instance) return &o;
  return nullptr;
}

ObjectBox objectBox(const SceneObject& object, const Pose2& pose, const Scene& scene) {
  // Extent of the shapes in the object's own frame (shapes turned within it included).
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& shape : object.shapes) {
    const WorldShape local = placeShape(shape, 0.0, 0.0, 0.0, 0.0, 0);
    lo = lo.cwiseMin(local.boundsMin());
    hi = hi.cwiseMax(local.boundsMax());
  }
  ObjectBox box;
  if (object.shapes.empty()) return box;
  const Eigen::Vector3d mid = 0.5 * (lo + hi);
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  box.centre = {pose.x + c * mid.x() - s * mid.y(), pose.y + s * mid.x() + c * mid.y(),
                scene.groundHeight(pose.x, pose.y) + mid.z()};
  box.length = hi.x() - lo.x();
  box.width = hi.y() - lo.y();
  box.height = hi.z() - lo.z();
  box.yaw = pose.yaw;
  return box;
}

void placeObject(const SceneObject& object, const Pose2& pose, const Scene& scene, std::vector<WorldShape>& out) {
  const double z = scene.groundHeight(pose.x, pose.y);
  const uint32_t label = object.label();
  for (const auto& shape : object.shapes) out.push_back(placeShape(shape, pose.x, pose.y, z, pose.yaw, label));
}

}  // namespace cndt::sim
