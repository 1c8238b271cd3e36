#pragma once
// Pose refinement while mapping: each scan is registered against the map
// built so far before it is inserted, starting from the pose it came with.
//
// Odometry and SLAM poses drift slowly, so the correction C_k found for scan
// k (the rigid motion, in the world frame, that takes the given pose to the
// registered one: T_k = C_k P_k) is the best first guess for scan k + 1; the
// refiner carries it forward. A scan that cannot be registered (an empty
// map, too few matched cells, a step beyond the acceptance bounds) keeps the
// carried correction, so one bad match does not lose the track.

#include <vector>

#include <Eigen/Geometry>
#include <octomap/Pointcloud.h>

#include "cndt_octomap/registration/ScanMatcher.h"

namespace cndt::registration {

/// What refining one scan did.
struct ScanCorrection {
  ScanMatchResult match;
  /// C_k: the correction applied to the scan (world frame).
  Eigen::Isometry3d correction = Eigen::Isometry3d::Identity();
};

class PoseRefiner {
 public:
  explicit PoseRefiner(const ScanMatchSettings& settings = {});

  /// Registers the scan (world frame, as insertPointCloud takes it) against
  /// `map` and moves it in place: points, sensor origin and its pose
  /// T_world_sensor all get the correction. Call before inserting it.
  ScanCorrection refine(const ClusteredNdtOcTree& map, octomap::Pointcloud& points, octomap::point3d& origin,
                        Eigen::Isometry3d& world_sensor);

  /// The correction carried to the next scan.
  const Eigen::Isometry3d& correction() const { return correction_; }
  const ScanMatchSettings& settings() const { return settings_; }
  size_t scansRefined() const { return refined_; }
  size_t scansRejected() const { return rejected_; }

 private:
  ScanMatchSettings settings_;
  Eigen::Isometry3d correction_ = Eigen::Isometry3d::Identity();
  size_t refined_ = 0;
  size_t rejected_ = 0;
};

/// Moves a world-frame cloud rigidly by T, in double precision.
void moveRigidly(octomap::Pointcloud& points, const Eigen::Isometry3d& T);

}  // namespace cndt::registration
