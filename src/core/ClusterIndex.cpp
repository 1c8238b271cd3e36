#include "cndt_octomap/ClusterIndex.h"

#include <algorithm>
#include <stdexcept>

namespace cndt {

uint32_t ClusterIndex::create(uint16_t label, uint16_t instance) {
  uint32_t id;
  if (!free_ids_.empty()) {
    id = *free_ids_.begin();
    free_ids_.erase(free_ids_.begin());
  } else {
    id = static_cast<uint32_t>(clusters_.size());
    clusters_.emplace_back();
  }
  Cluster& c = clusters_[id];
  c = Cluster{};
  c.parent = id;
  c.label = label;
  c.instance = instance;
  c.live = true;
  ++live_roots_;
  return id;
}

uint32_t ClusterIndex::find(uint32_t id) {
  uint32_t root = id;
  while (clusters_[root].parent != root) root = clusters_[root].parent;
  while (clusters_[id].parent != root) {  // path compression
    const uint32_t next = clusters_[id].parent;
    clusters_[id].parent = root;
    id = next;
  }
  return root;
}

uint32_t ClusterIndex::findConst(uint32_t id) const {
  while (clusters_[id].parent != id) id = clusters_[id].parent;
  return id;
}

uint32_t ClusterIndex::unite(uint32_t a, uint32_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return a;
  // Union by size; equal sizes keep the smaller id, so the result does not
  // depend on the order of the arguments.
  const size_t sa = clusters_[a].members.size(), sb = clusters_[b].members.size();
  if (sb > sa || (sb == sa && b < a)) std::swap(a, b);
  Cluster& root = clusters_[a];
  Cluster& absorbed = clusters_[b];
  root.members.insert(root.members.end(), absorbed.members.begin(), absorbed.members.end());
  absorbed.members.clear();
  absorbed.members.shrink_to_fit();
  absorbed.parent = a;
  --live_roots_;
  absorbed_.push_back(b);
  return a;
}

void ClusterIndex::release(uint32_t id) {
  Cluster& c = clusters_[id];
  if (!c.live) return;
  if (c.parent == id) --live_roots_;
  c = Cluster{};
  c.parent = id;
  free_ids_.insert(id);
}

void ClusterIndex::addMember(uint32_t root, const octomap::OcTreeKey& key) {
  clusters_[root].members.push_back(key);
}

bool ClusterIndex::removeMember(uint32_t root, const octomap::OcTreeKey& key) {
  auto& m = clusters_[root].members;
  auto it = std::find(m.begin(), m.end(), key);
  if (it == m.end()) return false;
  *it = m.back();
  m.pop_back();
  return true;
}

void ClusterIndex::canonicalize() {
  for (uint32_t id : absorbed_) {
    Cluster& c = clusters_[id];
    c = Cluster{};
    c.parent = id;
    free_ids_.insert(id);
  }
  absorbed_.clear();
}

size_t ClusterIndex::largestClusterSize() const {
  size_t best = 0;
  for (size_t id = 1; id < clusters_.size(); ++id)
    if (clusters_[id].live && clusters_[id].parent == id)
      best = std::max(best, clusters_[id].members.size());
  return best;
}

size_t ClusterIndex::memoryUsage() const {
  size_t bytes = clusters_.capacity() * sizeof(Cluster) + free_ids_.size() * 40;
  for (const auto& c : clusters_) bytes += c.members.capacity() * sizeof(octomap::OcTreeKey);
  return bytes;
}

void ClusterIndex::clear() { *this = ClusterIndex(); }

ClusterIndex::Snapshot ClusterIndex::snapshot() const {
  Snapshot s;
  s.id_capacity = static_cast<uint32_t>(clusters_.size());
  for (uint32_t id = 1; id < clusters_.size(); ++id) {
    const Cluster& c = clusters_[id];
    if (c.live && c.parent == id) s.live.push_back({id, c.label, c.instance});
  }
  return s;
}

void ClusterIndex::restore(const Snapshot& s) {
  if (s.id_capacity < 1) throw std::invalid_argument("cluster id capacity must be >= 1");
  ClusterIndex fresh;
  fresh.clusters_.assign(s.id_capacity, Cluster{});
  for (uint32_t id = 0; id < s.id_capacity; ++id) fresh.clusters_[id].parent = id;
  for (const auto& e : s.live) {
    if (e.id == 0 || e.id >= s.id_capacity || fresh.clusters_[e.id].live)
      throw std::invalid_argument("invalid or repeated cluster id");
    Cluster& c = fresh.clusters_[e.id];
    c.live = true;
    c.label = e.label;
    c.instance = e.instance;
    ++fresh.live_roots_;
  }
  for (uint32_t id = 1; id < s.id_capacity; ++id)
    if (!fresh.clusters_[id].live) fresh.free_ids_.insert(id);
  *this = std::move(fresh);
}

}  // namespace cndt
