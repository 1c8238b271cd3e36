#include "cndt_octomap/registration/PoseRefiner.h"

#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::registration {

PoseRefiner::PoseRefiner(const ScanMatchSettings& settings) : settings_(settings) { settings_.validate(); }

void moveRigidly(octomap::Pointcloud& points, const Eigen::Isometry3d& T) {
  for (size_t i = 0; i < points.size(); ++i) {
    octomap::point3d& p = points[i];
    const Eigen::Vector3d q = T * Eigen::Vector3d(p.x(), p.y(), p.z());
    p = octomap::point3d(float(q.x()), float(q.y()), float(q.z()));
  }
}

ScanCorrection PoseRefiner::refine(const ClusteredNdtOcTree& map, octomap::Pointcloud& points,
                                   octomap::point3d& origin, Eigen::Isometry3d& world_sensor) {
  ScanCorrection out;
  const Eigen::Vector3d o(origin.x(), origin.y(), origin.z());
  out.match = matchScan(map, points, o, correction_, settings_);
  // An empty map (the first scan) is no failure: there is nothing to match.
  if (out.match.accepted)
    ++refined_;
  else if (map.size() > 0)
    ++rejected_;
  correction_ = out.match.correction;
  out.correction = correction_;
  moveRigidly(points, correction_);
  const Eigen::Vector3d moved = correction_ * o;
  origin = octomap::point3d(float(moved.x()), float(moved.y()), float(moved.z()));
  world_sensor = correction_ * world_sensor;
  return out;
}

}  // namespace cndt::registration
