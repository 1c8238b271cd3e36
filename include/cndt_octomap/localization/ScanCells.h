#pragma once
// The scan side of NDT-MCL: a scan turned into NDT cells (Saarinen et al.
// 2013), points grouped by voxel of a grid aligned with the sensor frame,
// one Gaussian per voxel that holds enough points.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "cndt_octomap/localization/Gaussian.h"

namespace cndt::localization {

struct ScanCellSettings {
  /// Voxel edge (m); NDT-MCL uses the map's resolution.
  double resolution_m = 0.6;
  /// Points a voxel needs for a Gaussian.
  uint32_t min_points = 3;
  /// Covariance eigenvalues are raised to at least lambda_max / this (the
  /// map's NdtSensorModel::eigenvalue_ratio).
  double eigenvalue_ratio = 1000.0;
  /// Points closer to the sensor than this are dropped (m).
  double min_range_m = 2.5;
  /// Points farther than this are dropped (m).
  double max_range_m = 120.0;
};

struct ScanCell {
  Gaussian gaussian;    ///< sensor frame; sample covariance (N - 1), regularised
  uint32_t points = 0;  ///< points in the voxel
};

/// The NDT cells of one scan, points in the sensor frame. Cells come in a
/// fixed order (by voxel index), whatever the order of the points;
/// non-finite points and voxels whose covariance is degenerate are skipped.
std::vector<ScanCell> computeScanCells(const std::vector<Eigen::Vector3d>& points_sensor,
                                       const ScanCellSettings& settings);

}  // namespace cndt::localization
