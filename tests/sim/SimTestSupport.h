#pragma once
// Helpers shared by the simulator's suites.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "cndt_octomap/SemanticKittiLabels.h"
#include "cndt_octomap/sim/Lidar.h"
#include "cndt_octomap/sim/RayCaster.h"

namespace cndt::sim::test {

inline Eigen::Vector3d worldPoint(const SimulatedScan& scan, size_t i) {
  return scan.T_world_sensor * scan.points[i].head<3>().cast<double>();
}

/// Distance from p to the nearest surface in `scene` that carries `label`:
/// the shapes with that label and, for ground classes, the band tops and
/// kerb faces of that class.
inline double distanceToLabelledSurface(const SceneSnapshot& scene, const Eigen::Vector3d& p, uint32_t label) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : scene.shapes())
    if (s.label == label) best = std::min(best, distanceToSurface(s, p));
  if (labelInstance(label) != 0) return best;
  const auto& bands = scene.ground().bands();
  for (size_t i = 0; i < bands.size(); ++i) {
    if (bands[i].class_id != labelClass(label)) continue;
    const double dy = std::max({0.0, scene.ground().bandMin(i) - p.y(), p.y() - bands[i].y_max});
    best = std::min(best, std::hypot(dy, p.z() - bands[i].height_m));
  }
  for (size_t i = 0; i + 1 < bands.size(); ++i) {
    const double lo = std::min(bands[i].height_m, bands[i + 1].height_m);
    const double hi = std::max(bands[i].height_m, bands[i + 1].height_m);
    if (lo == hi) continue;
    const GroundBand& higher = bands[i].height_m > bands[i + 1].height_m ? bands[i] : bands[i + 1];
    if (higher.class_id != labelClass(label)) continue;
    const double dz = std::max({0.0, p.z() - hi, lo - p.z()});
    best = std::min(best, std::hypot(p.y() - bands[i].y_max, dz));
  }
  return best;
}

}  // namespace cndt::sim::test
