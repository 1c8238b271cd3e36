#pragma once
// A tiny ray-cast world for unit tests: a ground plane and axis-aligned
// boxes with SemanticKITTI labels, seen by a spinning LiDAR. Scenes are built
// inside the tests so every expectation can be stated exactly.

#include <octomap/Pointcloud.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt::test {

struct Box {
  Eigen::Vector3d min, max;
  uint32_t label;  ///< SemanticKITTI encoding
  bool present = true;
};

struct Scene {
  bool ground = true;
  double ground_z = 0.0;
  uint32_t ground_label = makeLabel(40, 0);  // road
  std::vector<Box> boxes;
};

struct LidarPattern {
  int beams = 32;
  double min_elev_deg = -25.0;
  double max_elev_deg = 5.0;
  int azimuth_steps = 720;
  double max_range = 60.0;
  double min_range = 0.5;
};

struct Scan {
  octomap::Pointcloud points;
  std::vector<uint32_t> labels;
  octomap::point3d origin;
};

inline bool intersectBox(const Box& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                         double& t_hit) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < b.min[a] || o[a] > b.max[a]) return false;
      continue;
    }
    double ta = (b.min[a] - o[a]) / d[a], tb = (b.max[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  t_hit = t0;
  return t0 > 1e-9;
}

/// Nearest surface along each beam; returns no point for beams that hit nothing.
inline Scan castScan(const Scene& scene, const Eigen::Vector3d& origin,
                     const LidarPattern& lidar = {}) {
  Scan scan;
  scan.origin = octomap::point3d(static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                                 static_cast<float>(origin.z()));
  for (int b = 0; b < lidar.beams; ++b) {
    const double elev = (lidar.min_elev_deg + (lidar.max_elev_deg - lidar.min_elev_deg) * b /
                                                  std::max(1, lidar.beams - 1)) *
                        M_PI / 180.0;
    for (int a = 0; a < lidar.azimuth_steps; ++a) {
      const double az = 2.0 * M_PI * a / lidar.azimuth_steps;
      const Eigen::Vector3d d(std::cos(elev) * std::cos(az), std::cos(elev) * std::sin(az),
                              std::sin(elev));
      double best = lidar.max_range;
      uint32_t label = 0;
      bool hit = false;
      if (scene.ground && d.z() < 0.0) {
        const double t = (scene.ground_z - origin.z()) / d.z();
        if (t > 0.0 && t < best) {
          best = t;
          label = scene.ground_label;
          hit = true;
        }
      }
      for (const Box& box : scene.boxes) {
        if (!box.present) continue;
        double t;
        if (intersectBox(box, origin, d, t) && t < best) {
          best = t;
          label = box.label;
          hit = true;
        }
      }
      if (!hit || best < lidar.min_range) continue;
      const Eigen::Vector3d p = origin + best * d;
      scan.points.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                            static_cast<float>(p.z()));
      scan.labels.push_back(label);
    }
  }
  return scan;
}

/// A car-sized box (4.4 x 1.8 m, from 0.35 m ground clearance up to 1.5 m)
/// centred at (x, y).
inline Box carBox(double x, double y, uint32_t label, double length = 4.4, double width = 1.8,
                  double height = 1.5) {
  return Box{Eigen::Vector3d(x - length / 2, y - width / 2, 0.35),
             Eigen::Vector3d(x + length / 2, y + width / 2, height), label};
}

/// A Velodyne HDL-64E-like pattern: 64 beams from +2 to -24.8 degrees.
inline LidarPattern hdl64(int azimuth_steps = 1800) {
  LidarPattern p;
  p.beams = 64;
  p.min_elev_deg = -24.8;
  p.max_elev_deg = 2.0;
  p.azimuth_steps = azimuth_steps;
  p.max_range = 80.0;
  return p;
}

}  // namespace cndt::test
