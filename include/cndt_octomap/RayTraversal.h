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

/// Calls visit(key) for each voxel from origin_key up to, not including,
/// end_key. The keys must be the voxels containing `origin` and `end`
/// (key = floor(coord / resolution) + 32768, as OctoMap computes them).
/// Steps are bounded by the L1 key distance and never pass the end voxel on
/// any axis, so rounding can neither loop nor overshoot. Returns the number
/// of voxels visited.
template <typename Visit>
size_t traverseRayKeys(const octomap::OcTreeKey& origin_key, const octomap::OcTreeKey& end_key,
                       const Eigen::Vector3d& origin, const Eigen::Vector3d& end,
                       double resolution, Visit&& visit) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr int kCenter = 32768;  // OctoMap's tree_max_val at depth 16
  int cur[3], last[3], step[3];
  double t_max[3], t_delta[3];
  size_t remaining = 0;
  for (int a = 0; a < 3; ++a) {
    cur[a] = origin_key[a];
    last[a] = end_key[a];
    remaining += static_cast<size_t>(std::abs(last[a] - cur[a]));
    const double d = end[a] - origin[a];
    if (last[a] == cur[a] || d == 0.0) {
      step[a] = (last[a] > cur[a]) ? 1 : (last[a] < cur[a] ? -1 : 0);
      // A zero component with differing keys is a rounding corner: step it last.
      t_max[a] = step[a] == 0 ? kInf : std::numeric_limits<double>::max();
      t_delta[a] = kInf;
      continue;
    }
    step[a] = d > 0.0 ? 1 : -1;
    const double boundary = (cur[a] - kCenter + (d > 0.0 ? 1 : 0)) * resolution;
    t_max[a] = (boundary - origin[a]) / d;
    t_delta[a] = resolution / std::abs(d);
  }
  size_t visited = 0;
  octomap::OcTreeKey key;
  for (;;) {
    key[0] = static_cast<octomap::key_type>(cur[0]);
    key[1] = static_cast<octomap::key_type>(cur[1]);
    key[2] = static_cast<octomap::key_type>(cur[2]);
    if (remaining == 0) break;
    visit(key);
    ++visited;
    // Advance on the axis whose boundary comes first, among those that have
    // not reached the end voxel yet.
    int axis = -1;
    double best = kInf;
    for (int a = 0; a < 3; ++a) {
      if (cur[a] == last[a]) continue;
      if (axis < 0 || t_max[a] < best) {
        axis = a;
        best = t_max[a];
      }
    }
    cur[axis] += step[axis];
    t_max[axis] += t_delta[axis];
    --remaining;
  }
  return visited;
}

}  // namespace cndt
