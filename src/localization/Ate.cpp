#include "cndt_octomap/localization/Ate.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cndt::localization {

namespace {

void requireSameSize(size_t a, size_t b) {
  if (a != b)
    throw std::invalid_argument("ATE: the estimate has " + std::to_string(a) + " poses, the truth " +
                                std::to_string(b));
}

double rms(const std::vector<double>& e) {
  double sum = 0.0;
  for (double v : e) sum += v * v;
  return e.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(e.size()));
}

}  // namespace

Eigen::Isometry2d alignRigid2d(const std::vector<Eigen::Vector2d>& estimate,
                               const std::vector<Eigen::Vector2d>& truth) {
  requireSameSize(estimate.size(), truth.size());
  Eigen::Isometry2d T = Eigen::Isometry2d::Identity();
  if (estimate.empty()) return T;
  Eigen::Vector2d mean_e = Eigen::Vector2d::Zero(), mean_t = Eigen::Vector2d::Zero();
  for (size_t k = 0; k < estimate.size(); ++k) {
    mean_e += estimate[k];
    mean_t += truth[k];
  }
  mean_e /= static_cast<double>(estimate.size());
  mean_t /= static_cast<double>(truth.size());
  // The rotation maximising sum t_k . R e_k (centred): in 2D the SVD of the
  // cross-covariance reduces to this angle, never a reflection.
  double dot = 0.0, cross = 0.0;
  for (size_t k = 0; k < estimate.size(); ++k) {
    const Eigen::Vector2d e = estimate[k] - mean_e, t = truth[k] - mean_t;
    dot += e.x() * t.x() + e.y() * t.y();
    cross += e.x() * t.y() - e.y() * t.x();
  }
  const double angle = (dot == 0.0 && cross == 0.0) ? 0.0 : std::atan2(cross, dot);
  T.linear() = Eigen::Rotation2Dd(angle).toRotationMatrix();
  T.translation() = mean_t - T.linear() * mean_e;
  return T;
}

std::vector<double> translationErrors2d(const std::vector<Eigen::Vector2d>& estimate,
                                        const std::vector<Eigen::Vector2d>& truth) {
  requireSameSize(estimate.size(), truth.size());
  std::vector<double> errors(estimate.size());
  for (size_t k = 0; k < estimate.size(); ++k) errors[k] = (truth[k] - estimate[k]).norm();
  return errors;
}

AteResult computeAte(const std::vector<Eigen::Vector2d>& estimate, const std::vector<Eigen::Vector2d>& truth,
                     double lost_threshold_m) {
  AteResult r;
  r.lost_threshold_m = lost_threshold_m;
  const std::vector<double> errors = translationErrors2d(estimate, truth);
  r.poses = errors.size();
  if (errors.empty()) return r;

  r.rmse_m = rms(errors);
  double sum = 0.0;
  for (double e : errors) {
    sum += e;
    r.max_m = std::max(r.max_m, e);
    if (e > lost_threshold_m) ++r.lost;
  }
  r.mean_m = sum / static_cast<double>(errors.size());
  r.lost_fraction = static_cast<double>(r.lost) / static_cast<double>(errors.size());
  std::vector<double> sorted = errors;
  std::sort(sorted.begin(), sorted.end());
  const size_t half = sorted.size() / 2;
  r.median_m = sorted.size() % 2 ? sorted[half] : 0.5 * (sorted[half - 1] + sorted[half]);

  const Eigen::Isometry2d T = alignRigid2d(estimate, truth);
  std::vector<Eigen::Vector2d> aligned(estimate.size());
  for (size_t k = 0; k < estimate.size(); ++k) aligned[k] = T * estimate[k];
  r.aligned_rmse_m = rms(translationErrors2d(aligned, truth));
  r.alignment_yaw_rad = Eigen::Rotation2Dd(T.linear()).angle();
  r.alignment_translation_m = T.translation();
  return r;
}

AteResult computeAte(const std::vector<Eigen::Isometry3d>& estimate, const std::vector<Eigen::Isometry3d>& truth,
                     double lost_threshold_m) {
  std::vector<Eigen::Vector2d> e(estimate.size()), t(truth.size());
  for (size_t k = 0; k < estimate.size(); ++k) e[k] = estimate[k].translation().head<2>();
  for (size_t k = 0; k < truth.size(); ++k) t[k] = truth[k].translation().head<2>();
  return computeAte(e, t, lost_threshold_m);
}

}  // namespace cndt::localization
