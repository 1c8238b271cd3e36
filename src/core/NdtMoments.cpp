#include "cndt_octomap/NdtMoments.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace cndt {

std::array<float, 6> packSymmetric(const Eigen::Matrix3d& m) {
  return {static_cast<float>(m(0, 0)), static_cast<float>(m(0, 1)), static_cast<float>(m(0, 2)),
          static_cast<float>(m(1, 1)), static_cast<float>(m(1, 2)), static_cast<float>(m(2, 2))};
}

Eigen::Matrix3d unpackSymmetric(const std::array<float, 6>& v) {
  Eigen::Matrix3d m;
  m << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  return m;
}

Eigen::Matrix3d NdtMoments::scatterMatrix() const { return unpackSymmetric(scatter); }

Eigen::Matrix3d NdtMoments::covariance() const {
  if (count < 2.0f) return Eigen::Matrix3d::Zero();
  return scatterMatrix() / (static_cast<double>(count) - 1.0);
}

void NdtMoments::scale(double factor) {
  count = static_cast<float>(count * factor);
  for (float& s : scatter) s = static_cast<float>(s * factor);
}

void NdtMoments::merge(double n2, const Eigen::Vector3d& mean2, const Eigen::Matrix3d& S2,
                       double max_count) {
  if (n2 <= 0.0) return;
  double n1 = count;
  Eigen::Matrix3d S1 = scatterMatrix();
  Eigen::Matrix3d S2c = S2;
  // Keep N at the cap: old points give way first; a batch larger than the
  // cap on its own is itself scaled down to the cap.
  if (n2 >= max_count) {
    S2c *= max_count / n2;
    n2 = max_count;
    n1 = 0.0;
    S1.setZero();
  } else if (n1 + n2 > max_count) {
    const double keep = max_count - n2;
    S1 *= keep / n1;
    n1 = keep;
  }
  const Eigen::Vector3d mean1 = meanVector();
  const double n = n1 + n2;
  const Eigen::Vector3d diff = mean1 - mean2;
  const Eigen::Vector3d merged_mean = mean1 + (mean2 - mean1) * (n2 / n);
  const Eigen::Matrix3d merged_S = S1 + S2c + (n1 * n2 / n) * diff * diff.transpose();
  count = static_cast<float>(n);
  mean = {static_cast<float>(merged_mean.x()), static_cast<float>(merged_mean.y()),
          static_cast<float>(merged_mean.z())};
  scatter = packSymmetric(merged_S);
}

namespace {

// The eigen-decomposition of a covariance with its eigenvalues raised to at
// least lambda_max / eigenvalue_ratio; false when it is not finite or all its
// points coincide. `raised`: whether any eigenvalue was below the floor.
bool flooredEigen(const Eigen::Matrix3d& covariance, double eigenvalue_ratio, Eigen::Vector3d& eval,
                  Eigen::Matrix3d& vectors, bool& raised) {
  if (!covariance.allFinite()) return false;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance);
  eval = solver.eigenvalues();  // ascending
  const double lambda_max = eval(2);
  // A Gaussian of (nearly) coincident points says nothing about a ray.
  if (!(lambda_max > 1e-9)) return false;
  const double floor = lambda_max / eigenvalue_ratio;
  raised = eval(0) < floor;
  for (int i = 0; i < 3; ++i) eval(i) = std::max(eval(i), floor);
  vectors = solver.eigenvectors();
  return true;
}

}  // namespace

bool regularizedInverseCovariance(const Eigen::Matrix3d& covariance, double eigenvalue_ratio,
                                  Eigen::Matrix3d& inverse) {
  Eigen::Vector3d eval;
  Eigen::Matrix3d V;
  bool raised = false;
  if (!flooredEigen(covariance, eigenvalue_ratio, eval, V, raised)) return false;
  inverse = V * eval.cwiseInverse().asDiagonal() * V.transpose();
  return inverse.allFinite();
}

bool regularizeCovariance(Eigen::Matrix3d& covariance, double eigenvalue_ratio) {
  Eigen::Vector3d eval;
  Eigen::Matrix3d V;
  bool raised = false;
  if (!flooredEigen(covariance, eigenvalue_ratio, eval, V, raised)) return false;
  if (!raised) return true;  // nothing to raise
  const Eigen::Matrix3d regularized = V * eval.asDiagonal() * V.transpose();
  if (!regularized.allFinite()) return false;
  covariance = 0.5 * (regularized + regularized.transpose());
  return true;
}

double maxLikelihoodPointOnRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                               const Eigen::Vector3d& mean, const Eigen::Matrix3d& inverse) {
  // minimise (o + t d - mu)^T A (o + t d - mu):  t* = d^T A (mu - o) / d^T A d
  const Eigen::Vector3d Ad = inverse * direction;
  const double denom = direction.dot(Ad);
  if (!(denom > 0.0)) return 0.0;
  return std::max(0.0, Ad.dot(mean - origin) / denom);
}

}  // namespace cndt
