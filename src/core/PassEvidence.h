#pragma once
// The free evidence of one ray through one cell's Gaussian (NDT-OM step 3),
// and the fixed point it is summed in: integers add associatively, so any
// thread count and any order of rays give the same bits.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "cndt_octomap/NdtMoments.h"
#include "cndt_octomap/SensorModel.h"

namespace cndt::detail {

constexpr double kFixedScale = 16777216.0;  // 2^24: log-odds to fixed point
// The sensor noise grows with the distance t of x_ML from the sensor:
// s = sensor_noise_m + kNoiseGrowth_m * t / kNoiseGrowthRange_m.
constexpr double kNoiseGrowth_m = 0.5;
constexpr double kNoiseGrowthRange_m = 30.0;

inline int64_t toFixed(double v) { return std::llround(v * kFixedScale); }
inline double fromFixed(int64_t v) { return static_cast<double>(v) / kFixedScale; }
inline double logit(double p) { return std::log(p / (1.0 - p)); }

struct PassResult {
  bool counted = false;   // false: x_ML lies beyond the ray's end, no evidence
  bool decisive = false;  // h (1 - e) > p_th (or h > p_th, the paper's test)
  double log_odds = 0.0;  // n * logit(p)
};

/// The evidence of a ray of n points from `origin` along unit `dir`, ending
/// `length` further, through the Gaussian (mean, inverse covariance inv).
/// A pass whose x_ML has a squared Mahalanobis distance above zero_beyond
/// (zeroPassDistance) returns its known result, log-odds 0 and not
/// decisive, without the exponentials and the logarithm.
inline PassResult passEvidence(const NdtSensorModel& model, const Eigen::Vector3d& mean, const Eigen::Matrix3d& inv,
                               const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double length, double n,
                               double zero_beyond) {
  PassResult r;
  const double t = maxLikelihoodPointOnRay(origin, dir, mean, inv);
  if (t > length) return r;
  const Eigen::Vector3d x = origin + t * dir;
  const Eigen::Vector3d dx = x - mean;
  const double q = dx.dot(inv * dx);
  r.counted = true;
  if (q > zero_beyond) return r;
  const double h = std::exp(-0.5 * q);  // likelihood of x_ML
  const double s = model.sensor_noise_m + kNoiseGrowth_m * t / kNoiseGrowthRange_m;
  const double to_end = length - t;                             // |x_ML - z|
  const double e = std::exp(-to_end * to_end / (2.0 * s * s));  // x_ML explained by the hit itself
  const double p = std::max(model.min_pass_probability, 0.5 - model.eta * h * (1.0 - e));
  // Decisive: the ray passed through the Gaussian where the hit does not
  // explain it (h (1 - e) > p_th), i.e. its free evidence is strong.
  r.decisive = (model.decisive_needs_free_evidence ? h * (1.0 - e) : h) > model.decisive_likelihood;
  r.log_odds = n * logit(p);
  return r;
}

/// The squared Mahalanobis distance beyond which the pass of a ray of at
/// most max_points points adds exactly nothing (infinity: no such bound).
///
/// With h < h0 = 1e-9 / (max_points eta): x = eta h (1 - e) < 1e-9 / n, so
/// p = 0.5 - x (above the floor p_min when p_min < 0.5 - 1e-6), and the
/// computed |logit(p)| is at most 4x + 4e-16 (the rounding of p and of the
/// ratio near 1). For n <= max_points <= 1e6, |n logit(p)| < 4.4e-9, which
/// is 0.074 in fixed point and rounds to 0. And h < h0 <= p_th keeps the
/// pass from being decisive under either test. A ray crosses many
/// Gaussians far from their surface; their passes skip the exponentials
/// and the logarithm.
inline double zeroPassDistance(const NdtSensorModel& model, double max_points) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!(model.eta > 0.0) || !(max_points > 0.0) || max_points > 1e6) return kInf;
  const double h0 = 1e-9 / (max_points * model.eta);
  if (!(h0 <= model.decisive_likelihood) || !(model.min_pass_probability < 0.5 - 1e-6)) return kInf;
  return -2.0 * std::log(h0);
}

}  // namespace cndt::detail
