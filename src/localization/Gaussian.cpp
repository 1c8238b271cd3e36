#include "cndt_octomap/localization/Gaussian.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace cndt::localization {

bool regularizeCovariance(Eigen::Matrix3d& covariance, double eigenvalue_ratio) {
  if (!covariance.allFinite()) return false;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance);
  Eigen::Vector3d eval = solver.eigenvalues();  // ascending
  const double lambda_max = eval(2);
  if (!(lambda_max > 1e-9)) return false;
  const double floor = lambda_max / eigenvalue_ratio;
  if (eval(0) >= floor) return true;  // nothing to raise
  for (int i = 0; i < 3; ++i) eval(i) = std::max(eval(i), floor);
  const Eigen::Matrix3d& V = solver.eigenvectors();
  const Eigen::Matrix3d regularized = V * eval.asDiagonal() * V.transpose();
  if (!regularized.allFinite()) return false;
  covariance = 0.5 * (regularized + regularized.transpose());
  return true;
}

}  // namespace cndt::localization
