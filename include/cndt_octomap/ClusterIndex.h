#pragma once
// The cluster index beside the tree: a union-find (disjoint-set forest with
// path compression and union by size) over cluster ids, holding per cluster
// its member cells, their count and the cluster's label. Cells store their
// cluster id; ids are made canonical (every cell names its root) at the end
// of every scan, so ids seen through the API are always roots.
//
// Storage grows with the clusters in use, not with the ids handed out: live
// clusters sit in a hash map and free ids below the high-water mark are kept
// as intervals (so a corrupt file's huge id cannot allocate anything).

// OcTreeKey.h needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include <cstdint>
#include <map>
#include <unordered_map>
#include <vector>

namespace cndt {

class ClusterIndex {
 public:
  struct Cluster {
    uint32_t parent = 0;       ///< union-find parent; == id for a root
    uint16_t label = 0;        ///< semantic class of the object
    uint16_t instance = 0;     ///< instance id (instance-aware clustering), else 0
    bool live = false;         ///< id in use
    std::vector<octomap::OcTreeKey> members;  ///< roots only: member cells
    // What the last scan that touched the cluster saw of it (recomputed
    // every scan, not saved):
    uint64_t last_scan = 0;         ///< scanCount() of that scan
    float observed_passes = 0.0f;   ///< E: sum of delta_j e_j over observed members
  };

  /// A new cluster (no members yet); returns its id (>= 1).
  /// Ids are reused smallest-first, so allocation is independent of the
  /// order in which clusters died.
  uint32_t create(uint16_t label, uint16_t instance);
  /// Root of `id`'s set, compressing the path.
  uint32_t find(uint32_t id);
  /// Root of `id` without modifying the forest.
  uint32_t findConst(uint32_t id) const;
  /// Joins the sets of roots a and b by size (ties: the smaller id stays
  /// root); the absorbed cluster's members move to the root. Returns the root.
  uint32_t unite(uint32_t a, uint32_t b);
  /// Frees an id whose cluster has no members and which no other id points
  /// to (absorbed ids are freed by canonicalize()).
  void release(uint32_t id);

  void addMember(uint32_t root, const octomap::OcTreeKey& key);
  /// Removes `key` from the root's members (order not kept); returns false if
  /// it was not a member. Linear in the cluster's size: cells leave rarely.
  bool removeMember(uint32_t root, const octomap::OcTreeKey& key);

  /// Ids absorbed by unite() since the last canonicalize(): their members'
  /// cells still name them and must be relabelled to the root.
  const std::vector<uint32_t>& absorbedIds() const { return absorbed_; }
  /// Frees every absorbed id (call after relabelling their cells).
  void canonicalize();

  bool isLive(uint32_t id) const {
    auto it = clusters_.find(id);
    return it != clusters_.end() && it->second.live;
  }
  /// The cluster of a live id (precondition: isLive(id) or absorbed this scan).
  const Cluster& cluster(uint32_t id) const { return clusters_.at(id); }
  Cluster& cluster(uint32_t id) { return clusters_.at(id); }
  /// Number of live root clusters.
  size_t count() const { return live_roots_; }
  /// One past the largest id in use (ids above are free).
  /// f(id, cluster) for every live root cluster, in no particular order.
  template <typename F>
  void forEachRoot(F&& f) {
    for (auto& [id, c] : clusters_)
      if (c.live && c.parent == id) f(id, c);
  }
  /// Size of the largest cluster (members), 0 without clusters.
  size_t largestClusterSize() const;
  /// Heap bytes held by the index.
  size_t memoryUsage() const;
  void clear();

  /// Exact state for saving (ids and free list; members are rebuilt from the
  /// cells on load).
  struct Snapshot {
    struct Entry {
      uint32_t id;
      uint16_t label, instance;
    };
    uint32_t id_capacity = 1;  ///< one past the largest live id
    std::vector<Entry> live;   ///< sorted by id
  };
  Snapshot snapshot() const;
  /// Restores ids from a snapshot (members empty). Throws std::invalid_argument
  /// on an inconsistent snapshot.
  void restore(const Snapshot& s);

 private:
  void freeId(uint32_t id);

  std::unordered_map<uint32_t, Cluster> clusters_;  // live ids (and ids absorbed this scan)
  std::map<uint32_t, uint32_t> free_ranges_;         // free ids [first, last] below next_id_
  uint32_t next_id_ = 1;                             // id 0 = "no cluster"
  std::vector<uint32_t> absorbed_;
  size_t live_roots_ = 0;
};

}  // namespace cndt
