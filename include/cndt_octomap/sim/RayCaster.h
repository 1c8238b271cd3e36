#pragma once
// Exact ray casting against a scene frozen at one instant. The ground is
// intersected analytically; all other shapes sit in a 2D uniform grid over
// their footprints, walked cell by cell along the ray (a 2D DDA) and left as
// soon as the nearest hit so far lies before the next cell. Street scenes are
// flat and wide, so a 2D grid culls as well as a 3D structure, and the few
// shapes per cell are also culled by their height range.
//
// A snapshot is immutable once built; casting rays is const and safe from
// several threads.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "cndt_octomap/sim/Ground.h"
#include "cndt_octomap/sim/Scene.h"
#include "cndt_octomap/sim/Shape.h"

namespace cndt::sim {

struct RayHit {
  bool hit = false;
  double distance_m = 0.0;  ///< along the (unit) ray direction
  uint32_t label = 0;       ///< SemanticKITTI encoding of what was hit
  float reflectivity = 0.0f;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< outward surface normal
};

struct RayCasterSettings {
  double cell_size_m = 2.0;        ///< grid cell edge; street shapes are 0.2-30 m wide
  size_t max_cells = 4'000'000;    ///< larger worlds get coarser cells
};

class SceneSnapshot {
 public:
  SceneSnapshot() = default;
  SceneSnapshot(GroundProfile ground, std::vector<WorldShape> shapes,
                const RayCasterSettings& settings = {});

  /// Nearest surface along origin + t * direction, 0 < t < max_range_m.
  /// `direction` must be unit length.
  RayHit castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                 double max_range_m) const;

  const GroundProfile& ground() const { return ground_; }
  const std::vector<WorldShape>& shapes() const { return shapes_; }

 private:
  void buildGrid(const RayCasterSettings& settings);
  void testCell(size_t cell, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double z_lo,
                double z_hi, double& best_t, int& best_shape) const;

  GroundProfile ground_;
  std::vector<WorldShape> shapes_;
  std::vector<float> z_min_, z_max_;  ///< per shape, for the height cull
  // Grid in compressed rows: cell c holds cell_items_[cell_start_[c] .. cell_start_[c+1]).
  double grid_x0_ = 0.0, grid_y0_ = 0.0, cell_ = 1.0;
  long nx_ = 0, ny_ = 0;
  std::vector<uint32_t> cell_start_;
  std::vector<uint32_t> cell_items_;
};

/// The scene of `traversal` at time t (s of that traversal): every object
/// present then, placed at its pose.
SceneSnapshot snapshotAt(const Scene& scene, size_t traversal, double time_s,
                         const RayCasterSettings& settings = {});

/// Free-function form of SceneSnapshot::castRay.
inline RayHit castRay(const SceneSnapshot& scene, const Eigen::Vector3d& origin,
                      const Eigen::Vector3d& direction, double max_range_m) {
  return scene.castRay(origin, direction, max_range_m);
}

}  // namespace cndt::sim
