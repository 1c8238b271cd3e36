#include "cndt_octomap/localization/ScanCells.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace cndt::localization {

namespace {

// 21 bits per axis: +-2^20 voxels, over 600 km at 0.6 m.
constexpr int64_t kAxisOffset = int64_t{1} << 20;

bool voxelKey(const Eigen::Vector3d& p, double inverse_resolution, uint64_t& key) {
  uint64_t k = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const double v = std::floor(p[axis] * inverse_resolution);
    if (!(v >= -static_cast<double>(kAxisOffset) && v < static_cast<double>(kAxisOffset))) return false;
    k |= static_cast<uint64_t>(static_cast<int64_t>(v) + kAxisOffset) << (21 * axis);
  }
  key = k;
  return true;
}

}  // namespace

std::vector<ScanCell> computeScanCells(const std::vector<Eigen::Vector3d>& points_sensor,
                                       const ScanCellSettings& settings) {
  if (!(settings.resolution_m > 0.0)) throw std::invalid_argument("scan cells: resolution_m must be positive");
  if (!(settings.eigenvalue_ratio >= 1.0))
    throw std::invalid_argument("scan cells: eigenvalue_ratio must be at least 1");
  const double inverse_resolution = 1.0 / settings.resolution_m;
  const double min_r2 = settings.min_range_m * settings.min_range_m;
  const double max_r2 = settings.max_range_m * settings.max_range_m;

  // Points grouped by voxel: sorting (key, index) pairs gives a fixed order
  // of cells and of the points within each.
  std::vector<std::pair<uint64_t, uint32_t>> keyed;
  keyed.reserve(points_sensor.size());
  for (size_t i = 0; i < points_sensor.size(); ++i) {
    const Eigen::Vector3d& p = points_sensor[i];
    const double r2 = p.squaredNorm();
    if (!(r2 >= min_r2 && r2 <= max_r2)) continue;  // also NaN
    uint64_t key;
    if (voxelKey(p, inverse_resolution, key)) keyed.emplace_back(key, static_cast<uint32_t>(i));
  }
  std::sort(keyed.begin(), keyed.end());

  std::vector<ScanCell> cells;
  const uint32_t min_points = std::max<uint32_t>(settings.min_points, 2);
  for (size_t begin = 0; begin < keyed.size();) {
    size_t end = begin + 1;
    while (end < keyed.size() && keyed[end].first == keyed[begin].first) ++end;
    const size_t n = end - begin;
    if (n >= min_points) {
      // Moments about the first point: small offsets, no cancellation.
      const Eigen::Vector3d ref = points_sensor[keyed[begin].second];
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      Eigen::Matrix3d sum_sq = Eigen::Matrix3d::Zero();
      for (size_t j = begin; j < end; ++j) {
        const Eigen::Vector3d d = points_sensor[keyed[j].second] - ref;
        sum += d;
        sum_sq.noalias() += d * d.transpose();
      }
      const double count = static_cast<double>(n);
      const Eigen::Vector3d mean_offset = sum / count;
      ScanCell cell;
      cell.points = static_cast<uint32_t>(n);
      cell.gaussian.mean = ref + mean_offset;
      cell.gaussian.covariance = (sum_sq - count * mean_offset * mean_offset.transpose()) / (count - 1.0);
      if (regularizeCovariance(cell.gaussian.covariance, settings.eigenvalue_ratio)) cells.push_back(cell);
    }
    begin = end;
  }
  return cells;
}

}  // namespace cndt::localization
