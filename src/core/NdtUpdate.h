#pragma once
// The per-scan update of a ClusteredNdtOcTree in the NDT modes, one short
// pipeline (NdtUpdate::runSteps; docs/design.md has the equations):
//   1. the scan's local NDT grid            (buildScanGrid)
//   2. one ray per local cell, weight n     (castRays: exact 3D DDA, passEvidence:
//                                            x_ML, h, e, p on each traversed cell)
//   3. one update per touched cell          (collectCellEvidence, Morton order)
//   4. memberships and shared evidence      (ClusterUpdate, c-ndt-om only)
//   5. the write to the tree                (writeToTree: log-odds, Gaussians,
//                                            labels, evidence counts, free cells cleared)
//   6. ghosts and region growing            (ClusterUpdate, c-ndt-om only)

// OcTreeKey.h needs these first.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <octomap/OcTreeKey.h>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "CellIndex.h"
#include "FlatKeyMap.h"
#include "ScanBlockMap.h"
#include "cndt_octomap/LocalNdtGrid.h"

namespace cndt {

// Ray evidence is accumulated in fixed point (integers add associatively,
// so any thread count and any order of rays give the same bits).

/// A traversed voxel in a thread's table.
/// Set on its first visit in a scan (its block's `visited` bit says which
/// entries are set). Four bytes, so that a block of 64 is five cache lines:
/// a voxel without a Gaussian keeps its miss count here, one with a pass
/// record keeps it in the record.
struct TraversalEntry {
  /// >= 0: the index of its PassRecord; < 0: -1 - the points of the rays
  /// through it (a scan has fewer than 2^31 points).
  int32_t state = -1;
  bool hasPass() const { return state >= 0; }
  uint32_t missPoints() const { return static_cast<uint32_t>(-1 - state); }  ///< without a pass record
};

/// A traversed voxel that holds a payload or a scan Gaussian.
struct PassRecord {
  ClusteredNdtOcTreeNode* node = nullptr;  ///< the map cell, if it has a payload
  int32_t scan_gaussian = 0;               ///< 1-based index of the local cell whose Gaussian judges it, or 0
  uint32_t miss_points = 0;                ///< points of rays through it while it had no valid Gaussian
  int64_t pass_fx = 0;                     ///< free evidence of non-decisive passes
  int64_t decisive_fx = 0;                 ///< free evidence of decisive passes (h (1-e) > p_th)
  uint32_t decisive_rays = 0;
};

/// One thread's ray tables, kept from scan to scan. After the rays, its
/// blocks are listed in Morton order (`block_order`) and the table itself is
/// what step 3 reads: a voxel's Morton code is its block's, shifted, with
/// its place in the block below, so walking the sorted blocks voxel by voxel
/// visits the thread's voxels in Morton order without a copy of them.
struct RayScratch {
  struct BlockRef {
    uint64_t morton;  ///< of the block (a key with every coordinate divided by 4)
    const detail::ScanBlockMap<TraversalEntry>::Block* block;
  };
  detail::ScanBlockMap<TraversalEntry> map;
  std::vector<PassRecord> passes;
  std::vector<BlockRef> block_order, block_order_scratch;
  size_t traversed = 0;
  // The block of the last voxel visited: most steps of a ray stay in it.
  detail::ScanBlockMap<TraversalEntry>::Block* last_block = nullptr;
  uint64_t last_block_key = 0;
};

/// The inverse covariance of a local cell (its mean is the cell's), used
/// for map cells that have no Gaussian yet.
struct ScanGaussian {
  Eigen::Matrix3d inverse;
  bool valid = false;
};

/// One map cell to update, in Morton order. Laid out in 64 bytes, one
/// cache line: a scan's list is copied and walked in full.
struct CellUpdate {
  uint64_t morton = 0;
  ClusteredNdtOcTreeNode* node = nullptr;  ///< the payload cell before this scan, if any
  octomap::OcTreeKey key;
  // Set by the cluster step for members (the counts feed the membership
  // test before the update is applied):
  bool counts_given = false;
  float hit_log_odds = 0.0f;       ///< n * logit(p_hit) of the local cell ending here
  float decisive_log_odds = 0.0f;  ///< free evidence of decisive passes
  float other_log_odds = 0.0f;     ///< misses and grazing passes
  float shared_log_odds = 0.0f;    ///< w_cluster * delta_i * sum_{j != i} delta_j S_j
  int32_t local_cell = -1;
  uint32_t decisive_rays = 0;
  float own_weight = 1.0f;         ///< w_own for cluster members, 1 elsewhere
  float new_hits = 0.0f, new_passes = 0.0f;  ///< with counts_given

  float ownLogOdds() const { return hit_log_odds + decisive_log_odds + other_log_odds; }
};
static_assert(sizeof(CellUpdate) == 64, "CellUpdate is meant to fill one cache line");

/// The update of `key` in a scan's list sorted by Morton code, if it has one
/// (binary search).
const CellUpdate* findCellUpdate(const std::vector<CellUpdate>& updates, const octomap::OcTreeKey& key);

class NdtUpdate {
 public:
  explicit NdtUpdate(ClusteredNdtOcTree& tree);

  /// An NDT-OM / C-NDT-OM scan; labels may be null.
  void run(const octomap::Pointcloud& points, const uint32_t* labels,
           const octomap::point3d& origin, double maxrange);
  /// Whether the C-NDT-OM cluster step runs: mode c-ndt-om, clustering
  /// enabled and w_cluster > 0 (otherwise the update is exactly NDT-OM's).
  static bool clusteringActive(const ClusteredNdtOcTree& tree);
  /// OctoMap's occupancy update (exactly OcTree's values) plus labels and
  /// moments collected on the endpoint cells.
  void runOctoMapLabelled(const octomap::Pointcloud& points, const uint32_t* labels,
                          const octomap::point3d& origin, double maxrange);

  /// Recomputes every cell's regularised inverse covariance (settings changed).
  static void refreshAllGaussians(ClusteredNdtOcTree& tree);

 private:
  enum class Clamp { Ndt, OctoMap };

  void runSteps(const octomap::Pointcloud& points, const uint32_t* labels, const octomap::point3d& origin,
                double maxrange);
  void buildScanGrid(const octomap::Pointcloud& points, const uint32_t* labels, const octomap::point3d& origin,
                     double maxrange, LocalNdtGrid& grid);
  void castRays(const LocalNdtGrid& grid, const octomap::point3d& origin);
  void prepareScanGaussians(const LocalNdtGrid& grid, detail::BlockMaskedMap<uint32_t>& scan_gaussian_of);
  void collectCellEvidence(const LocalNdtGrid& grid);
  struct ApplyResult;
  struct ApplyTask {
    ClusteredNdtOcTreeNode* node;
    unsigned depth;
    bool just_created;
    CellUpdate* begin;
    CellUpdate* end;
  };
  /// Applies updates_, then the cluster step's via-cluster updates.
  void writeToTree(const LocalNdtGrid& grid, Clamp clamp);
  void applyList(std::vector<CellUpdate>& list, const LocalNdtGrid& grid, Clamp clamp);
  void applyRecurs(ClusteredNdtOcTreeNode* node, unsigned depth, bool just_created,
                   CellUpdate* begin, CellUpdate* end, const LocalNdtGrid& grid, Clamp clamp,
                   ApplyResult& r, std::vector<ApplyTask>* split = nullptr, size_t split_size = 0,
                   std::vector<ClusteredNdtOcTreeNode*>* top = nullptr);
  void applyLeaf(ClusteredNdtOcTreeNode& node, const CellUpdate& u, const LocalNdtGrid& grid,
                 Clamp clamp, ApplyResult& r);
  /// The log-odds bounds of the clamp.
  std::pair<double, double> clampBounds(Clamp clamp) const;
  /// Whether every update of [begin, end) would leave a leaf of value
  /// `node`'s (no payload) as it is: no hit, and the clamped sum unchanged.
  bool updatesLeaveAsIs(const ClusteredNdtOcTreeNode& node, const CellUpdate* begin, const CellUpdate* end,
                        Clamp clamp) const;
  ClusteredNdtOcTreeNode* createChild(ClusteredNdtOcTreeNode* node, unsigned i, ApplyResult& r);
  bool pruneChildren(ClusteredNdtOcTreeNode* node, ApplyResult& r);
  void clearCell(ClusteredNdtOcTreeNode& node, const CellUpdate& u, ApplyResult& r);
  /// f(i) for i in [0, n), on the tree's threads (in order on one thread).
  void parallelFor(size_t n, size_t grain, const std::function<void(size_t)>& f);
  void mergeHit(NdtCell& cell, const LocalNdtCell& local) const;

  ClusteredNdtOcTree& tree_;
  std::vector<CellUpdate>& updates_;  // the tree's scratch buffer, kept between scans
  ScanUpdateStats stats_;
};

}  // namespace cndt
