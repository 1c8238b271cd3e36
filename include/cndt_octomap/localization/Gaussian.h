#pragma once
// A normal distribution of an NDT cell as NDT-MCL matches it: mean and a
// regularised covariance.

#include <Eigen/Core>

namespace cndt::localization {

struct Gaussian {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();             ///< m
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  ///< m^2, regularised
};

/// Raises the eigenvalues of a symmetric covariance to at least
/// lambda_max / eigenvalue_ratio, as the map does before inverting (a plane's
/// flat Gaussian stays invertible). Returns false, leaving `covariance`
/// alone, when it is degenerate: non-finite or lambda_max <= 1e-9 m^2
/// (coincident points).
bool regularizeCovariance(Eigen::Matrix3d& covariance, double eigenvalue_ratio);

}  // namespace cndt::localization
