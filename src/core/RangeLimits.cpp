#include "RangeLimits.h"

#include <cmath>

namespace cndt::detail {
namespace {

// Squared range as `cndt map` has always computed it in OctoMap mode (the
// offset in float, the square in double), so its maps keep their bytes.
double squaredRange(const octomap::point3d& p, const octomap::point3d& origin) {
  const octomap::point3d d = p - origin;
  return static_cast<double>(d.x()) * d.x() + static_cast<double>(d.y()) * d.y() +
         static_cast<double>(d.z()) * d.z();
}

}  // namespace

double octoMapMaxRange(double maxrange, const NdtSensorModel& model) {
  if (maxrange > 0.0) return maxrange;
  return std::isfinite(model.max_range_m) ? model.max_range_m : -1.0;
}

size_t keepPointsFromRange(const octomap::Pointcloud& points, const uint32_t* labels,
                           const octomap::point3d& origin, double min_range_m, octomap::Pointcloud& kept,
                           std::vector<uint32_t>* kept_labels) {
  const double min_r2 = min_range_m * min_range_m;
  kept.clear();
  kept.reserve(points.size());
  if (kept_labels) {
    kept_labels->clear();
    kept_labels->reserve(points.size());
  }
  size_t closer = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (squaredRange(points[i], origin) < min_r2) {
      ++closer;
      continue;
    }
    kept.push_back(points[i]);
    if (kept_labels) kept_labels->push_back(labels[i]);
  }
  return closer;
}

size_t countPointsBeyond(const octomap::Pointcloud& points, const octomap::point3d& origin,
                         double max_range_m) {
  if (max_range_m <= 0.0) return 0;
  const double max_r2 = max_range_m * max_range_m;
  size_t n = 0;
  for (size_t i = 0; i < points.size(); ++i)
    if (squaredRange(points[i], origin) > max_r2) ++n;
  return n;
}

}  // namespace cndt::detail
