#pragma once
// The Gaussian of an NDT cell kept as moments: point count N, mean and
// scatter matrix S = sum (x - mean)(x - mean)^T. Moments of two point sets
// merge exactly with the parallel-variance formula
//   S = S1 + S2 + n1 n2 / (n1 + n2) (mu1 - mu2)(mu1 - mu2)^T,
// so a cell never needs its points again.

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace cndt {

struct NdtMoments {
  float count = 0.0f;                      ///< N, possibly fractional after capping
  std::array<float, 3> mean{};             ///< world frame (m)
  std::array<float, 6> scatter{};          ///< S upper triangle: xx xy xz yy yz zz (m^2)

  Eigen::Vector3d meanVector() const { return {mean[0], mean[1], mean[2]}; }
  Eigen::Matrix3d scatterMatrix() const;
  /// Sample covariance S / (N - 1); zero for N < 2.
  Eigen::Matrix3d covariance() const;

  /// Merges a point set of n points with mean `mean2` and scatter `S2`. If
  /// the total exceeds `max_count`, the old moments are down-weighted first
  /// so that N stays at the cap and recent points keep their influence.
  void merge(double n, const Eigen::Vector3d& mean2, const Eigen::Matrix3d& S2,
             double max_count);
  /// Scales N and S by `factor` (mean unchanged).
  void scale(double factor);

  bool operator==(const NdtMoments& o) const {
    return count == o.count && mean == o.mean && scatter == o.scatter;
  }
};

/// Inverse of the covariance with its eigenvalues raised to at least
/// lambda_max / eigenvalue_ratio (thin Gaussians of planes stay invertible).
/// Returns false (and leaves `inverse` alone) when the covariance is
/// degenerate: fewer than 2 points, non-finite, or lambda_max ~ 0.
/// Raises the eigenvalues of a symmetric covariance to at least
/// lambda_max / eigenvalue_ratio (a plane's flat Gaussian stays invertible).
/// Returns false, leaving `covariance` alone, when it is degenerate:
/// non-finite or lambda_max <= 1e-9 m^2 (coincident points). NDT-MCL uses it
/// on map and scan cells, as the map does before inverting.
bool regularizeCovariance(Eigen::Matrix3d& covariance, double eigenvalue_ratio);
bool regularizedInverseCovariance(const Eigen::Matrix3d& covariance, double eigenvalue_ratio,
                                  Eigen::Matrix3d& inverse);

/// Parameter t in [0, inf) of the point x_ML = origin + t * direction (unit
/// direction) with maximum likelihood under N(mean, inverse^-1): the
/// minimiser of the Mahalanobis distance along the line, clamped to t >= 0.
double maxLikelihoodPointOnRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                               const Eigen::Vector3d& mean, const Eigen::Matrix3d& inverse);

/// Packs/unpacks a symmetric 3x3 matrix as its upper triangle xx xy xz yy yz zz.
std::array<float, 6> packSymmetric(const Eigen::Matrix3d& m);
Eigen::Matrix3d unpackSymmetric(const std::array<float, 6>& v);

}  // namespace cndt
