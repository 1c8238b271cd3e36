#pragma once
// Exact voxel traversal of a segment (Amanatides & Woo's 3D DDA) in OctoMap
// key space: every voxel the segment passes through, in order from the
// origin's voxel, the end voxel excluded (NDT-OM step 2).

// OcTreeKey.h needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace cndt {

/// The state of one segment's voxel walk (Amanatides & Woo), in OctoMap key
/// space: start it with RayStepper(...), then, while remaining() > 0, the
/// current voxel is one of the segment's and nextAxis() names the axis of
/// the step to the next one, advance(axis) takes it. The end voxel is never
/// entered as a current voxel while remaining() > 0. Steps are bounded by
/// the L1 key distance and never pass the end voxel on any axis, so
/// rounding can neither loop nor overshoot. Separate from the traversal
/// loop so that a walk that tracks more (a block of voxels, its place in
/// it) takes exactly the steps traverseRayKeys takes.
class RayStepper {
 public:
  /// The keys must be the voxels containing `origin` and `end` (key =
  /// floor(coord / resolution) + 32768, as OctoMap computes them).
  RayStepper(const octomap::OcTreeKey& origin_key, const octomap::OcTreeKey& end_key, const Eigen::Vector3d& origin,
             const Eigen::Vector3d& end, double resolution) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    constexpr int kCenter = 32768;  // OctoMap's tree_max_val at depth 16
    for (int a = 0; a < 3; ++a) {
      const int cur = origin_key[a], last = end_key[a];
      left_[a] = std::abs(last - cur);
      remaining_ += static_cast<size_t>(left_[a]);
      const double d = end[a] - origin[a];
      if (last == cur || d == 0.0) {
        step_[a] = (last > cur) ? 1 : (last < cur ? -1 : 0);
        // A zero component with differing keys is a rounding corner: step it last.
        t_max_[a] = step_[a] == 0 ? kInf : std::numeric_limits<double>::max();
        t_delta_[a] = kInf;
        continue;
      }
      step_[a] = d > 0.0 ? 1 : -1;
      const double boundary = (cur - kCenter + (d > 0.0 ? 1 : 0)) * resolution;
      t_max_[a] = (boundary - origin[a]) / d;
      t_delta_[a] = resolution / std::abs(d);
    }
  }

  /// Steps left to the end voxel.
  size_t remaining() const { return remaining_; }
  /// +1 or -1: the direction of axis a (0 on an axis the walk never steps).
  int step(int a) const { return step_[a]; }

  /// The axis whose boundary comes first, among those that have not reached
  /// the end voxel yet (the lowest of equal ones). remaining() must be > 0.
  int nextAxis() const {
    int axis = -1;
    double best = 0.0;
    for (int a = 0; a < 3; ++a) {
      if (left_[a] == 0) continue;
      if (axis < 0 || t_max_[a] < best) {
        axis = a;
        best = t_max_[a];
      }
    }
    return axis;
  }
  void advance(int axis) {
    t_max_[axis] += t_delta_[axis];
    --left_[axis];
    --remaining_;
  }

 private:
  int step_[3];
  int left_[3];  // steps left on each axis
  double t_max_[3], t_delta_[3];
  size_t remaining_ = 0;
};

/// Calls visit(key) for each voxel from origin_key up to, not including,
/// end_key (see RayStepper). Returns the number of voxels visited.
template <typename Visit>
size_t traverseRayKeys(const octomap::OcTreeKey& origin_key, const octomap::OcTreeKey& end_key,
                       const Eigen::Vector3d& origin, const Eigen::Vector3d& end,
                       double resolution, Visit&& visit) {
  RayStepper walk(origin_key, end_key, origin, end, resolution);
  octomap::OcTreeKey key = origin_key;
  size_t visited = 0;
  while (walk.remaining() > 0) {
    visit(key);
    ++visited;
    const int axis = walk.nextAxis();
    key[axis] = static_cast<octomap::key_type>(key[axis] + walk.step(axis));
    walk.advance(axis);
  }
  return visited;
}

}  // namespace cndt
