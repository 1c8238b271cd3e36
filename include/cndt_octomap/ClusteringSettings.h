#pragma once
// Settings of the C-NDT-OM clustering and cluster-aware update
// (docs/design.md). Saved in the .ot file so a reloaded map continues exactly.

#include <cstdint>
#include <string>
#include <vector>

#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt {

/// How a cell's membership delta in its cluster is estimated from its recent
/// hit/pass counts (o, e) and the cluster's other observed cells' (O, E).
enum class MembershipTest : uint8_t {
  /// Posterior probability that the cell shares the cluster's hit rate
  /// (Beta-binomial Bayes factor with prior pi); sound for small counts.
  BetaBinomial = 0,
  /// The paper's Pearson chi-square test: delta = P(chi2_1 > s).
  PearsonPValue = 1,
  /// The reference code's variant: the chi-square density at s, clamped to [0, 1].
  ChiSquareDensity = 2
};
const char* toString(MembershipTest test);
/// "beta-binomial", "pearson" or "chi2-density"; throws std::invalid_argument.
MembershipTest membershipTestFromString(const std::string& name);

struct ClusteringSettings {
  /// false: no clusters at all; `c-ndt-om` then gives exactly the `ndt-om` map.
  bool enabled = true;
  /// Classes whose cells are clustered (default: SemanticKITTI's movable and
  /// moving groups); static classes are updated cell by cell.
  std::vector<uint16_t> clusterable_classes = defaultClusterableClasses();
  /// Join only cells of the same instance id as well as class (the high 16
  /// bits of the label), so adjacent objects of one class stay apart.
  bool instance_aware = false;
  /// Weight of a cell's own evidence L_i.
  double w_own = 1.0;
  /// Weight of the shared evidence delta_i * sum_j delta_j S_j.
  double w_cluster = 1.0;
  MembershipTest membership_test = MembershipTest::BetaBinomial;
  /// Prior probability pi that a cell belongs to its cluster (Beta-binomial).
  double membership_prior = 0.9;
  /// A cell whose membership falls below this leaves its cluster.
  double leave_threshold = 0.05;
  /// gamma: recent evidence counts decay by this per observation (1 = lifetime).
  double evidence_decay = 0.8;
  /// Rule 1: share only decisive evidence (hits of the cluster's class, passes
  /// through the cell's Gaussian with h > p_th). Off: share everything.
  bool share_decisive_only = true;
  /// Rule 2: members that fall below 0 stay as ghosts while their cluster has
  /// an occupied member. Off: they are cleared at once (NDT-OM step 5).
  bool keep_ghosts = true;
  /// Rule 3: a hit of another class, or any hit on a ghost, takes the cell
  /// out of its cluster. Off: the cell stays in.
  bool eject_new_occupant = true;

  bool isClusterable(uint16_t class_id) const;
  /// Whether a cell of class `cls` and instance `inst` belongs to the same
  /// object as a cluster (or cell) of `other_cls` and `other_inst`: the same
  /// class, and with instance_aware the same instance too.
  bool sameObject(uint16_t cls, uint16_t inst, uint16_t other_cls, uint16_t other_inst) const {
    return cls == other_cls && (!instance_aware || inst == other_inst);
  }
  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const;
};

}  // namespace cndt
