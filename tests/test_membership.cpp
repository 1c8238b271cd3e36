// Membership tests against hand-computed values.

#include <gtest/gtest.h>

#include <cmath>

#include "cndt_octomap/Membership.h"

namespace cndt {
namespace {

double beta(double a, double b) { return std::tgamma(a) * std::tgamma(b) / std::tgamma(a + b); }

TEST(Membership, BetaBinomialMatchesTheFormula) {
  const double o = 3, e = 1, O = 20, E = 4, pi = 0.9;
  const double m_same = beta(O + 1 + o, E + 1 + e) / beta(O + 1, E + 1);
  const double m_own = beta(1 + o, 1 + e) / beta(1, 1);
  const double expected = pi * m_same / (pi * m_same + (1 - pi) * m_own);
  EXPECT_NEAR(membershipBetaBinomial(o, e, O, E, pi), expected, 1e-12);
}

TEST(Membership, BetaBinomialSeparatesOnlyWhatTheCountsSupport) {
  // Same rate: stays a member.
  EXPECT_GT(membershipBetaBinomial(4, 1, 40, 10, 0.9), 0.85);
  // A cell that only misses, in a cluster that only hits: leaves.
  EXPECT_LT(membershipBetaBinomial(0, 5, 50, 0.5, 0.9), 0.05);
  // One disagreeing observation lowers it, but is far from the 0.05 exit.
  const double one = membershipBetaBinomial(0, 1, 50, 0.5, 0.9);
  EXPECT_GT(one, 0.25);
  EXPECT_LT(one, 0.9);
  // Large counts stay finite.
  const double d = membershipBetaBinomial(1e4, 0, 0, 1e6, 0.9);
  EXPECT_GE(d, 0.0);
  EXPECT_LT(d, 1e-6);
}

TEST(Membership, PearsonPValueIsTheChiSquareTail) {
  // o = 5, e = 5 against p = 0.5: s = 0, p-value 1.
  EXPECT_NEAR(membershipPearsonPValue(5, 5, 50, 50), 1.0, 1e-12);
  // o = 10, e = 0 against p = 0.5: s = 25/5 + 25/5 = 10, P(chi2_1 > 10) = 0.001565.
  EXPECT_NEAR(membershipPearsonPValue(10, 0, 50, 50), 0.0015654, 1e-6);
  // Hits where the cluster never hit: impossible under the cluster's rate.
  EXPECT_EQ(membershipPearsonPValue(1, 0, 0, 10), 0.0);
}

TEST(Membership, ChiSquareDensityIsClampedToOne) {
  EXPECT_EQ(membershipChiSquareDensity(5, 5, 50, 50), 1.0);  // density -> inf at s = 0
  const double s = 10.0;
  EXPECT_NEAR(membershipChiSquareDensity(10, 0, 50, 50), std::exp(-s / 2) / std::sqrt(2 * M_PI * s), 1e-12);
}

TEST(Membership, NothingToCompareKeepsTheCurrentValue) {
  ClusteringSettings settings;
  EXPECT_EQ(updatedMembership(settings, 0.42, 0, 0, 10, 10), 0.42);
  EXPECT_EQ(updatedMembership(settings, 0.42, 3, 1, 0, 0), 0.42);
  settings.membership_test = MembershipTest::PearsonPValue;
  EXPECT_NEAR(updatedMembership(settings, 0.42, 10, 0, 50, 50), 0.0015654, 1e-6);
}

}  // namespace
}  // namespace cndt
