#pragma once
// A normal distribution of an NDT cell as NDT-MCL matches it: mean and a
// regularised covariance.

#include <Eigen/Core>

#include "cndt_octomap/NdtMoments.h"  // regularizeCovariance

namespace cndt::localization {

struct Gaussian {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();             ///< m
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  ///< m^2, regularised
};

}  // namespace cndt::localization
