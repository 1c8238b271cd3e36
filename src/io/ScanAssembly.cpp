#include "ScanAssembly.h"

namespace cndt::io::detail {

Scan beginScan(const std::string& source, size_t index, const Eigen::Isometry3d& T_world_sensor,
               size_t expected_points, bool with_labels) {
  Scan scan;
  scan.source = source;
  scan.index = index;
  scan.T_world_sensor = T_world_sensor;
  const Eigen::Vector3d t = T_world_sensor.translation();
  scan.origin = octomap::point3d(static_cast<float>(t.x()), static_cast<float>(t.y()),
                                 static_cast<float>(t.z()));
  scan.points.reserve(expected_points);
  if (with_labels) scan.labels.reserve(expected_points);
  return scan;
}

}  // namespace cndt::io::detail
