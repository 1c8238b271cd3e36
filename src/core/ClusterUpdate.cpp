#include "ClusterUpdate.h"

#include <algorithm>
#include <cmath>

#include "UpdateTuning.h"
#include "cndt_octomap/Membership.h"

namespace cndt {
namespace {

inline double logit(double p) { return std::log(p / (1.0 - p)); }

}  // namespace

ClusterUpdate::ClusterUpdate(const ClusteredNdtOcTree& tree, ClusterStepState state, std::vector<CellUpdate>& updates,
                             const std::vector<uint32_t>& notable, const LocalNdtGrid& grid, ScanUpdateStats& stats,
                             ParallelFor parallel_for)
    : tree_(tree),
      state_(state),
      clusters_(state.clusters),
      updates_(updates),
      notable_(notable),
      grid_(grid),
      stats_(stats),
      parallel_for_(std::move(parallel_for)),
      settings_(tree.getClusteringSettings()) {}

ClusteredNdtOcTreeNode* ClusterUpdate::cellAt(const octomap::OcTreeKey& key) const {
  auto* const* node = state_.cells.find(detail::packKey(key));
  return node ? *node : nullptr;
}

size_t ClusterUpdate::updatePartCount() const {
  return tree_.getThreadCount() <= 1 || notable_.size() < tuning::kSerialUpdates
             ? 1
             : tuning::kPartsPerThread * tree_.getThreadCount();
}

template <typename Keep>
std::vector<uint32_t> ClusterUpdate::selectUpdates(Keep keep) {
  const size_t n = notable_.size();
  const size_t parts = updatePartCount();
  std::vector<std::vector<uint32_t>> found(parts);
  parallel_for_(parts, [&](size_t p) {
    for (size_t k = p * n / parts; k < (p + 1) * n / parts; ++k)
      if (keep(notable_[k])) found[p].push_back(notable_[k]);
  });
  std::vector<uint32_t> all;
  for (const std::vector<uint32_t>& f : found) all.insert(all.end(), f.begin(), f.end());
  return all;
}

size_t ClusterUpdate::touchedIndex(uint32_t root) {
  auto [it, inserted] = touched_of_root_.emplace(root, touched_.size());
  if (inserted) touched_.push_back(Touched{root});
  return it->second;
}

bool ClusterUpdate::matchesCluster(const LocalNdtCell& local, const ClusterIndex::Cluster& c) const {
  if (local.labels.empty()) return false;
  const uint32_t label = local.labels.front().first;  // this scan's majority
  return settings_.sameObject(labelClass(label), labelInstance(label), c.label, c.instance);
}

double ClusterUpdate::matchingHitLogOdds(const LocalNdtCell& local,
                                         const ClusterIndex::Cluster& c) const {
  uint32_t points = 0;
  for (const auto& [label, n] : local.labels)
    if (settings_.sameObject(labelClass(label), labelInstance(label), c.label, c.instance)) points += n;
  return points * logit(tree_.getSensorModel().prob_hit);
}

void ClusterUpdate::leaveCluster(NdtCell& cell, const octomap::OcTreeKey& key, uint32_t root) {
  clusters_.removeMember(root, key);
  cell.cluster = 0;
  cell.membership = 0.0f;
  changed_roots_.push_back(root);
}

void ClusterUpdate::updateMemberships() {
  collectMembers();
  updateDeltas();
}

void ClusterUpdate::collectMembers() {
  ClusterIndex& clusters = clusters_;
  std::vector<CellUpdate>& updates = updates_;
  std::vector<MemberScratch>& members = members_;

  // Members the scan touched: rule 3, evidence counts, the S_i they share.
  const std::vector<uint32_t> observed_members = selectUpdates([&](size_t i) {
    const NdtCell* cell = updates[i].node ? updates[i].node->payload() : nullptr;
    return cell && cell->cluster != 0;
  });
  for (const uint32_t i : observed_members) {
    CellUpdate& u = updates[i];
    NdtCell* cell = u.node->payload();
    const uint32_t root = clusters.find(cell->cluster);
    const ClusterIndex::Cluster& c = clusters.cluster(root);
    const bool hit = u.local_cell >= 0;
    if (hit && settings_.eject_new_occupant) {
      const bool ghost = !tree_.isNodeOccupied(u.node);
      if (ghost || !matchesCluster(grid_.cells[u.local_cell], c)) {
        leaveCluster(*cell, u.key, root);  // a new occupant is not the old object
        // The cell's Gaussian and labels describe the old object: the new
        // occupant starts a cell of its own (else its old majority label
        // would grow it straight back into the old cluster).
        *cell = NdtCell{};
        continue;
      }
    }
    MemberScratch m = memberOf(u, *cell, c);
    m.update = i;
    m.touched = touchedIndex(root);
    u.counts_given = true;
    u.new_hits = static_cast<float>(m.o);
    u.new_passes = static_cast<float>(m.e);
    u.own_weight = static_cast<float>(settings_.w_own);
    if (m.observed) {
      touched_[m.touched].O += m.delta * m.o;
      touched_[m.touched].E += m.delta * m.e;
    }
    members.push_back(m);
  }
}

ClusterUpdate::MemberScratch ClusterUpdate::memberOf(const CellUpdate& u, const NdtCell& cell,
                                                     const ClusterIndex::Cluster& c) const {
  const double gamma = settings_.evidence_decay;
  const bool hit = u.local_cell >= 0;
  MemberScratch m;
  m.delta = cell.membership;
  // Rule 1: with share_decisive_only, S_i holds the hits of the cluster's
  // object and the decisive passes only.
  if (settings_.share_decisive_only)
    m.S = (hit ? matchingHitLogOdds(grid_.cells[u.local_cell], c) : 0.0) + u.decisive_log_odds;
  else
    m.S = u.ownLogOdds();
  // Recent evidence counts: a hit, or a decisive pass without a hit.
  if (hit) {
    m.observed = true;
    m.o = gamma * cell.hits + 1.0;
    m.e = gamma * cell.passes;
  } else if (u.decisive_rays > 0) {
    m.observed = true;
    m.o = gamma * cell.hits;
    m.e = gamma * cell.passes + 1.0;
  } else {
    m.o = cell.hits;
    m.e = cell.passes;
  }
  return m;
}

void ClusterUpdate::updateDeltas() {
  std::vector<CellUpdate>& updates = updates_;
  // Memberships against the cluster's other observed cells; below the
  // threshold a cell leaves (and shares nothing).
  for (MemberScratch& m : members_) {
    if (!m.observed) continue;
    const Touched& t = touched_[m.touched];
    const double O = std::max(0.0, t.O - m.delta * m.o);
    const double E = std::max(0.0, t.E - m.delta * m.e);
    m.delta = updatedMembership(settings_, m.delta, m.o, m.e, O, E);
    NdtCell& cell = *updates[m.update].node->payload();
    cell.membership = static_cast<float>(m.delta);
    if (m.delta < settings_.leave_threshold) {
      leaveCluster(cell, updates[m.update].key, t.root);
      updates[m.update].own_weight = 1.0f;  // outside clusters: L_i alone
      m.touched = SIZE_MAX;
    }
  }
}

void ClusterUpdate::shareEvidence() {
  ClusterIndex& clusters = clusters_;
  std::vector<CellUpdate>& updates = updates_;
  const std::vector<MemberScratch>& members = members_;
  for (const MemberScratch& m : members) {
    if (m.touched == SIZE_MAX || m.S == 0.0) continue;
    touched_[m.touched].sigma += m.delta * m.S;
    touched_[m.touched].any_shared = true;
  }

  // Every member receives w_cluster delta_i sum_{j != i} delta_j S_j.
  for (const MemberScratch& m : members) {
    if (m.touched == SIZE_MAX) continue;
    const Touched& t = touched_[m.touched];
    if (!t.any_shared) continue;
    updates[m.update].shared_log_odds =
        static_cast<float>(settings_.w_cluster * m.delta * (t.sigma - m.delta * m.S));
  }
  const uint64_t scan = tree_.scanCount();
  std::vector<CellUpdate>& via_cluster = state_.via_cluster_scratch;
  via_cluster.clear();
  for (const Touched& t : touched_) {
    ClusterIndex::Cluster& c = clusters.cluster(t.root);
    c.last_scan = scan;
    c.observed_passes = static_cast<float>(t.E);
    if (!t.any_shared) continue;
    ++stats_.clusters_touched;
    for (const octomap::OcTreeKey& key : c.members) {
      if (findCellUpdate(updates_, key)) continue;  // observed: done above
      ClusteredNdtOcTreeNode* node = cellAt(key);
      if (!node) continue;
      CellUpdate u;
      u.key = key;
      u.morton = mortonCode(key);
      u.node = node;
      u.own_weight = static_cast<float>(settings_.w_own);
      u.shared_log_odds =
          static_cast<float>(settings_.w_cluster * node->payload()->membership * t.sigma);
      via_cluster.push_back(u);
      ++stats_.cluster_cells_updated;
    }
  }
  // Applied after the scan's own updates, in a second walk of their own
  // (merging them in would copy the whole update list for a few cells).
  std::sort(via_cluster.begin(), via_cluster.end(),
            [](const CellUpdate& a, const CellUpdate& b) { return a.morton < b.morton; });
  state_.via_cluster_updates.swap(via_cluster);
}

void ClusterUpdate::clearVacatedClusters() {
  // Rule 2's other half: a cluster without an occupied member is gone, and
  // its ghosts with it.
  ClusterIndex& clusters = clusters_;
  std::vector<uint32_t> roots;
  for (const Touched& t : touched_) roots.push_back(t.root);
  roots.insert(roots.end(), changed_roots_.begin(), changed_roots_.end());
  std::sort(roots.begin(), roots.end());
  roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
  for (uint32_t root : roots) {
    if (!clusters.isLive(root)) continue;
    ClusterIndex::Cluster& c = clusters.cluster(root);
    bool occupied = false;
    for (const octomap::OcTreeKey& key : c.members) {
      const ClusteredNdtOcTreeNode* node = cellAt(key);
      if (node && tree_.isNodeOccupied(node)) {
        occupied = true;
        break;
      }
    }
    if (occupied) continue;
    const std::vector<octomap::OcTreeKey> ghosts = c.members;
    for (const octomap::OcTreeKey& key : ghosts) {
      ClusteredNdtOcTreeNode* node = cellAt(key);
      if (node && !tree_.isNodeOccupied(node)) detail::forgetCell(state_.cells, clusters_, key);
    }
    if (clusters.isLive(root) && clusters.cluster(root).members.empty()) clusters.release(root);
  }
}

// What growth reads does not change while it runs (occupancy, labels, hits
// of this scan), only cluster ids do: the cells that may grow and their
// eligible neighbours are found on the tree's threads (findGrowthSeeds),
// and the union-find work on them runs serially in Morton order.
void ClusterUpdate::growClusters() {
  const std::vector<GrowthPart> parts = findGrowthSeeds();
  std::vector<uint32_t> grown;
  for (const GrowthPart& part : parts)
    for (const GrowthSeed& seed : part.seeds) growFrom(seed, part, grown);
  // Canonical ids: every cell names its root.
  ClusterIndex& clusters = clusters_;
  for (uint32_t& id : grown) id = clusters.find(id);
  std::sort(grown.begin(), grown.end());
  grown.erase(std::unique(grown.begin(), grown.end()), grown.end());
  for (uint32_t root : grown) {
    for (const octomap::OcTreeKey& key : clusters.cluster(root).members)
      if (ClusteredNdtOcTreeNode* node = cellAt(key)) node->payload()->cluster = root;
  }
  clusters.canonicalize();
}

bool ClusterUpdate::canGrowInto(const ClusteredNdtOcTreeNode* node, uint16_t cls, uint16_t inst) const {
  if (!node || !tree_.isNodeOccupied(node)) return false;  // ghosts do not grow
  const LabelHistogram& labels = node->payload()->labels;
  const uint16_t own_cls = labels.majorityClass();
  if (own_cls != cls) return false;  // the instance is looked up only when it can matter
  return settings_.sameObject(own_cls, settings_.instance_aware ? labels.majorityInstance() : 0, cls, inst);
}

std::vector<ClusterUpdate::GrowthPart> ClusterUpdate::findGrowthSeeds() {
  const std::vector<CellUpdate>& updates = updates_;
  const size_t n = notable_.size();
  const size_t part_count = updatePartCount();
  std::vector<GrowthPart> parts(part_count);
  parallel_for_(part_count, [&](size_t p) {
    GrowthPart& part = parts[p];
    for (size_t k = p * n / part_count; k < (p + 1) * n / part_count; ++k) {
      const CellUpdate& u = updates[notable_[k]];
      if (u.local_cell < 0) continue;
      ClusteredNdtOcTreeNode* node = cellAt(u.key);
      if (!node || !tree_.isNodeOccupied(node)) continue;
      const NdtCell& cell = *node->payload();
      const uint16_t cls = cell.labels.majorityClass();
      if (!settings_.isClusterable(cls)) continue;
      const uint16_t inst = settings_.instance_aware ? cell.labels.majorityInstance() : 0;
      GrowthSeed seed{node, u.key, cls, inst, static_cast<uint32_t>(part.neighbours.size()), 0};
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            if (dx == 0 && dy == 0 && dz == 0) continue;
            const octomap::OcTreeKey nk(static_cast<octomap::key_type>(u.key[0] + dx),
                                        static_cast<octomap::key_type>(u.key[1] + dy),
                                        static_cast<octomap::key_type>(u.key[2] + dz));
            ClusteredNdtOcTreeNode* other = cellAt(nk);
            if (!canGrowInto(other, cls, inst)) continue;
            const CellUpdate* hit = findCellUpdate(updates_, nk);
            part.neighbours.push_back({nk, other, hit && hit->local_cell >= 0});
            ++seed.neighbours;
          }
      part.seeds.push_back(seed);
    }
  });
  return parts;
}

void ClusterUpdate::growFrom(const GrowthSeed& seed, const GrowthPart& part, std::vector<uint32_t>& grown) {
  ClusterIndex& clusters = clusters_;
  NdtCell& cell = *seed.node->payload();
  uint32_t root;
  if (cell.cluster == 0) {
    root = clusters.create(seed.cls, seed.inst);
    clusters.addMember(root, seed.key);
    cell.cluster = root;
    cell.membership = 1.0f;
  } else {
    root = clusters.find(cell.cluster);
    const ClusterIndex::Cluster& c = clusters.cluster(root);
    if (!settings_.sameObject(seed.cls, seed.inst, c.label, c.instance)) return;
  }
  for (uint32_t k = seed.first_neighbour; k < seed.first_neighbour + seed.neighbours; ++k) {
    const GrowthNeighbour& nb = part.neighbours[k];
    NdtCell& oc = *nb.node->payload();
    if (oc.cluster != 0) {
      const uint32_t r2 = clusters.find(oc.cluster);
      if (r2 == root) continue;
      const ClusterIndex::Cluster& c2 = clusters.cluster(r2);
      if (!settings_.sameObject(seed.cls, seed.inst, c2.label, c2.instance)) continue;
      root = clusters.unite(root, r2);
      grown.push_back(root);
    } else {
      // An unclustered neighbour joins only on fresh evidence of its own: a
      // hit in this scan (cells that left by membership stay out until they
      // are hit again).
      if (!nb.hit) continue;
      clusters.addMember(root, nb.key);
      oc.cluster = root;
      oc.membership = 1.0f;
    }
  }
}

}  // namespace cndt
