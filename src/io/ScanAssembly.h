#pragma once
// Building a Scan point by point: the one place where sensor-frame points
// become world points and where non-finite points are dropped and counted.

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <string>

#include "cndt_octomap/io/Scan.h"

namespace cndt::io::detail {

/// An empty scan from `source` with its pose set: origin = translation of
/// T_world_sensor. Reserves room for `expected_points` (callers pass a count
/// already bounded by the file's size).
Scan beginScan(const std::string& source, size_t index, const Eigen::Isometry3d& T_world_sensor,
               size_t expected_points, bool with_labels);

inline bool isFinitePoint(double x, double y, double z) {
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
}

/// Adds the sensor-frame point (x, y, z) as T_world_sensor * p, or counts it
/// in skipped_nonfinite (its label is dropped with it).
inline void addSensorPoint(Scan& scan, double x, double y, double z) {
  if (!isFinitePoint(x, y, z)) {
    ++scan.skipped_nonfinite;
    return;
  }
  const Eigen::Vector3d w = scan.T_world_sensor * Eigen::Vector3d(x, y, z);
  scan.points.push_back(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z()));
}
inline void addSensorPoint(Scan& scan, double x, double y, double z, uint32_t label) {
  if (!isFinitePoint(x, y, z)) {
    ++scan.skipped_nonfinite;
    return;
  }
  addSensorPoint(scan, x, y, z);
  scan.labels.push_back(label);
}

/// Adds a point that is already in the world frame (PCD logs).
inline void addWorldPoint(Scan& scan, double x, double y, double z) {
  if (!isFinitePoint(x, y, z)) {
    ++scan.skipped_nonfinite;
    return;
  }
  scan.points.push_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}
inline void addWorldPoint(Scan& scan, double x, double y, double z, uint32_t label) {
  if (!isFinitePoint(x, y, z)) {
    ++scan.skipped_nonfinite;
    return;
  }
  addWorldPoint(scan, x, y, z);
  scan.labels.push_back(label);
}

}  // namespace cndt::io::detail
