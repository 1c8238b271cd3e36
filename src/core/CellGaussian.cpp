#include "CellGaussian.h"

#include "cndt_octomap/NdtMoments.h"

namespace cndt::detail {

void refreshCellGaussian(const NdtSensorModel& model, NdtCell& cell) {
  cell.gaussian_valid = false;
  if (cell.moments.count < static_cast<float>(model.min_points_for_gaussian)) return;
  Eigen::Matrix3d inv;
  if (!regularizedInverseCovariance(cell.moments.covariance(), model.eigenvalue_ratio, inv)) return;
  cell.inverse_covariance = packSymmetric(inv);
  cell.gaussian_valid = true;
}

}  // namespace cndt::detail
