#include "cndt_octomap/Membership.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cndt {
namespace {

double logBeta(double a, double b) { return std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b); }

// Pearson's statistic; +inf when an observed count has zero expectation.
double pearsonStatistic(double o, double e, double O, double E) {
  const double n = o + e;
  const double p = O / (O + E);
  double s = 0.0;
  const double expected_hits = n * p, expected_passes = n * (1.0 - p);
  if (expected_hits > 0.0)
    s += (o - expected_hits) * (o - expected_hits) / expected_hits;
  else if (o > 0.0)
    return std::numeric_limits<double>::infinity();
  if (expected_passes > 0.0)
    s += (e - expected_passes) * (e - expected_passes) / expected_passes;
  else if (e > 0.0)
    return std::numeric_limits<double>::infinity();
  return s;
}

}  // namespace

double membershipBetaBinomial(double o, double e, double O, double E, double prior) {
  const double log_same = logBeta(O + 1.0 + o, E + 1.0 + e) - logBeta(O + 1.0, E + 1.0);
  const double log_own = logBeta(1.0 + o, 1.0 + e);  // B(1, 1) = 1
  // delta = 1 / (1 + (1-pi)/pi * m_own / m_same), in logs for large counts.
  const double log_ratio = std::log((1.0 - prior) / prior) + log_own - log_same;
  if (log_ratio > 700.0) return 0.0;
  return 1.0 / (1.0 + std::exp(log_ratio));
}

double membershipPearsonPValue(double o, double e, double O, double E) {
  const double s = pearsonStatistic(o, e, O, E);
  if (!std::isfinite(s)) return 0.0;
  return std::erfc(std::sqrt(s / 2.0));  // P(chi2_1 > s)
}

double membershipChiSquareDensity(double o, double e, double O, double E) {
  const double s = pearsonStatistic(o, e, O, E);
  if (!std::isfinite(s)) return 0.0;
  if (s <= 0.0) return 1.0;
  const double density = std::exp(-0.5 * s) / std::sqrt(2.0 * M_PI * s);
  return std::min(1.0, density);
}

double updatedMembership(const ClusteringSettings& settings, double current, double o, double e,
                         double O, double E) {
  if (!(o + e > 0.0) || !(O + E > 0.0)) return current;
  switch (settings.membership_test) {
    case MembershipTest::BetaBinomial:
      return membershipBetaBinomial(o, e, O, E, settings.membership_prior);
    case MembershipTest::PearsonPValue:
      return membershipPearsonPValue(o, e, O, E);
    case MembershipTest::ChiSquareDensity:
      return membershipChiSquareDensity(o, e, O, E);
  }
  return current;
}

}  // namespace cndt
