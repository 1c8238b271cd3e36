#pragma once
// The C-NDT-OM part of a scan's update (steps 4 and 6), around NDT-OM's
// per-cell evidence. For a cell i in cluster c with membership delta_i,
// L_i its own evidence of this scan and S_i the part that speaks for the
// object as a whole,
//   Delta l_i = w_own L_i + w_cluster delta_i sum_{j in c, j != i} delta_j S_j,
// applied to every member of c, observed in this scan or not.
//
// Step 4, before the write to the tree (updateMemberships, shareEvidence):
//   rule 3  a hit of another class, or any hit on a ghost, takes the cell out;
//   counts  o, e of observed members are updated (hit / decisive pass);
//   delta   recomputed against the cluster's other observed members (O, E);
//           below the leave threshold the cell leaves for real;
//   rule 1  S_i holds only decisive evidence: hits of the cluster's class and
//           passes through the cell's Gaussian with h > p_th;
//   share   every member gets its share, unobserved ones as extra updates.
// Step 6, after the write (clearVacatedClusters, growClusters):
//   rule 2  ghosts are cleared once their cluster has no occupied member;
//   growth  occupied cells hit in this scan join 26-neighbours of the same
//           class (and instance, if instance-aware) into clusters;
//   ids     cells of absorbed clusters are relabelled to their root.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "NdtUpdate.h"

namespace cndt {

/// The tree's state the cluster step changes, passed to it explicitly.
struct ClusterStepState {
  ClusterIndex& clusters;
  detail::CellIndex& cells;
  /// Out: members updated only through their cluster, sorted by Morton
  /// code (written after the scan's own updates).
  std::vector<CellUpdate>& via_cluster_updates;
  std::vector<CellUpdate>& via_cluster_scratch;
};

class ClusterUpdate {
 public:
  /// The step reads the tree through its public interface and changes only
  /// what `state` reaches (the clusters, the payload cells through the cell
  /// index) and the scan's sorted updates; it counts into `stats` and runs
  /// its parallel scans through `parallel_for`. `notable` lists, in order,
  /// the indices of the updates whose cell has a payload or a hit: the only
  /// ones its scans over the updates look at.
  ClusterUpdate(const ClusteredNdtOcTree& tree, ClusterStepState state, std::vector<CellUpdate>& updates,
                const std::vector<uint32_t>& notable, const LocalNdtGrid& grid, ScanUpdateStats& stats,
                ParallelFor parallel_for);
  /// Step 4a, before the write: rule 3, the evidence counts o, e of the
  /// members the scan touched, their memberships delta (leaving below the
  /// threshold) and the S_i each one shares.
  void updateMemberships();
  /// Step 4b: every member's share w_cluster delta_i sum_{j != i} delta_j S_j,
  /// the unobserved ones as extra updates.
  void shareEvidence();
  /// Step 6a, after the write: rule 2, ghosts of clusters without an
  /// occupied member are cleared.
  void clearVacatedClusters();
  /// Step 6b: region growing from the occupied cells hit in this scan.
  void growClusters();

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
  struct GrowthNeighbour {
    octomap::OcTreeKey key;
    ClusteredNdtOcTreeNode* node;
    bool hit;  // hit in this scan
  };
  struct GrowthSeed {
    ClusteredNdtOcTreeNode* node;
    octomap::OcTreeKey key;
    uint16_t cls, inst;
    uint32_t first_neighbour, neighbours;
  };
  struct GrowthPart {
    std::vector<GrowthSeed> seeds;
    std::vector<GrowthNeighbour> neighbours;
  };

  /// How many parts a parallel scan over the notable updates splits them
  /// into (part p: notable_[p n / parts, (p + 1) n / parts)).
  size_t updatePartCount() const;
  /// Indices i of notable updates with keep(i), in order: the scan runs on
  /// the tree's threads, the work on the few it selects stays serial (and
  /// so in a fixed order). keep(i) must be false for the others.
  template <typename Keep>
  std::vector<uint32_t> selectUpdates(Keep keep);
  size_t touchedIndex(uint32_t root);
  bool matchesCluster(const LocalNdtCell& local, const ClusterIndex::Cluster& c) const;
  double matchingHitLogOdds(const LocalNdtCell& local, const ClusterIndex::Cluster& c) const;
  void leaveCluster(NdtCell& cell, const octomap::OcTreeKey& key, uint32_t root);
  void collectMembers();
  MemberScratch memberOf(const CellUpdate& u, const NdtCell& cell, const ClusterIndex::Cluster& c) const;
  void updateDeltas();
  bool canGrowInto(const ClusteredNdtOcTreeNode* node, uint16_t cls, uint16_t inst) const;
  std::vector<GrowthPart> findGrowthSeeds();
  void growFrom(const GrowthSeed& seed, const GrowthPart& part, std::vector<uint32_t>& grown);
  ClusteredNdtOcTreeNode* cellAt(const octomap::OcTreeKey& key) const;

  const ClusteredNdtOcTree& tree_;
  ClusterStepState state_;
  ClusterIndex& clusters_;
  std::vector<CellUpdate>& updates_;
  const std::vector<uint32_t>& notable_;
  const LocalNdtGrid& grid_;
  ScanUpdateStats& stats_;
  ParallelFor parallel_for_;
  const ClusteringSettings& settings_;
  std::vector<MemberScratch> members_;  // members the scan touched (step 4)
  std::vector<Touched> touched_;
  std::unordered_map<uint32_t, size_t> touched_of_root_;
  std::vector<uint32_t> changed_roots_;  // clusters that lost members this scan
};

}  // namespace cndt
