#pragma once
// Membership delta of a cell in its cluster: how well the
// cell's recent hit/pass counts (o, e) agree with those of the cluster's
// other cells observed in the same scan (O, E), all delta-weighted.

#include "cndt_octomap/ClusteringSettings.h"

namespace cndt {

/// Posterior probability that the cell shares the cluster's hit rate:
///   m_same = B(O+1+o, E+1+e) / B(O+1, E+1),  m_own = B(1+o, 1+e) / B(1, 1),
///   delta = pi m_same / (pi m_same + (1 - pi) m_own),
/// B the beta function, computed through lgamma (sound for small counts).
double membershipBetaBinomial(double o, double e, double O, double E, double prior);

/// The paper's Pearson test with p = O/(O+E), n = o+e:
///   s = (o - n p)^2 / (n p) + (e - n (1-p))^2 / (n (1-p)),  delta = P(chi2_1 > s).
double membershipPearsonPValue(double o, double e, double O, double E);

/// The reference code's variant: the chi-square density (1 dof) at s,
/// clamped to [0, 1].
double membershipChiSquareDensity(double o, double e, double O, double E);

/// The test the settings choose. Returns `current` unchanged when there is
/// nothing to compare with (o + e = 0 or O + E = 0).
double updatedMembership(const ClusteringSettings& settings, double current, double o, double e,
                         double O, double E);

}  // namespace cndt
