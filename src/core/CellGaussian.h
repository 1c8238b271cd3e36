#pragma once
// The Gaussian a payload cell derives from its moments: what the ray model
// of step 2 reads. Recomputed when the moments change (step 5), when a map
// is read, and when the sensor model changes.

#include "cndt_octomap/NdtCell.h"
#include "cndt_octomap/SensorModel.h"

namespace cndt::detail {

/// Sets cell.gaussian_valid and cell.inverse_covariance from cell.moments:
/// valid once the cell holds min_points_for_gaussian points and its
/// covariance, eigenvalues raised to at least lambda_max / eigenvalue_ratio,
/// is invertible.
void refreshCellGaussian(const NdtSensorModel& model, NdtCell& cell);

}  // namespace cndt::detail
