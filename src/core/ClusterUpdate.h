#pragma once
// The C-NDT-OM part of a scan's update (DESIGN.md s.4-5), around NDT-OM's
// per-cell evidence. For a cell i in cluster c with membership delta_i,
// L_i its own evidence of this scan and S_i the part that speaks for the
// object as a whole,
//   Delta l_i = w_own L_i + w_cluster delta_i sum_{j in c, j != i} delta_j S_j,
// applied to every member of c, observed in this scan or not.
//
// Before the cells are updated (shareEvidence):
//   rule 3  a hit of another class, or any hit on a ghost, takes the cell out;
//   counts  o, e of observed members are updated (hit / decisive pass);
//   delta   recomputed against the cluster's other observed members (O, E);
//           below the leave threshold the cell leaves for real;
//   rule 1  S_i holds only decisive evidence: hits of the cluster's class and
//           passes through the cell's Gaussian with h > p_th;
//   share   every member gets its share, unobserved ones as extra updates.
// After (afterApply):
//   rule 2  ghosts are cleared once their cluster has no occupied member;
//   growth  occupied cells hit in this scan join 26-neighbours of the same
//           class (and instance, if instance-aware) into clusters;
//   ids     cells of absorbed clusters are relabelled to their root.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "NdtUpdate.h"

namespace cndt {

class ClusterUpdate {
 public:
  ClusterUpdate(NdtUpdate& update, const LocalNdtGrid& grid);
  void shareEvidence();
  void afterApply();

 private:
  struct Touched {
    uint32_t root;
    double O = 0.0, E = 0.0;   // delta-weighted counts of observed members
    double sigma = 0.0;        // sum of delta_j S_j over observed members
    bool any_shared = false;
  };
  struct MemberScratch {
    size_t update;      // index into updates_
    size_t touched;     // index into touched_
    double S = 0.0;
    double o = 0.0, e = 0.0;
    bool observed = false;
    double delta = 0.0;
  };

  /// How many parts a parallel scan over updates_ splits it into (part p:
  /// indices [p n / parts, (p + 1) n / parts)).
  size_t updatePartCount() const;
  /// Indices i of updates_ with keep(i), in order: the scan over all of a
  /// scan's updates runs on the tree's threads, the work on the few it
  /// selects stays serial (and so in a fixed order).
  template <typename Keep>
  std::vector<uint32_t> selectUpdates(Keep keep);
  size_t touchedIndex(uint32_t root);
  bool matchesCluster(const LocalNdtCell& local, const ClusterIndex::Cluster& c) const;
  double matchingHitLogOdds(const LocalNdtCell& local, const ClusterIndex::Cluster& c) const;
  void leaveCluster(NdtCell& cell, const octomap::OcTreeKey& key, uint32_t root);
  void clearVacatedClusters();
  void growClusters();
  ClusteredNdtOcTreeNode* cellAt(const octomap::OcTreeKey& key) const;

  NdtUpdate& update_;
  ClusteredNdtOcTree& tree_;
  const LocalNdtGrid& grid_;
  const ClusteringSettings& settings_;
  std::vector<Touched> touched_;
  std::unordered_map<uint32_t, size_t> touched_of_root_;
  std::vector<uint32_t> changed_roots_;  // clusters that lost members this scan
};

}  // namespace cndt
