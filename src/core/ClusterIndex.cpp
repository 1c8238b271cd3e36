#include "cndt_octomap/ClusterIndex.h"

#include <algorithm>
#include <new>
#include <stdexcept>

namespace cndt {

uint32_t ClusterIndex::create(uint16_t label, uint16_t instance) {
  uint32_t id;
  if (!free_ranges_.empty()) {  // the smallest free id
    auto first = free_ranges_.begin();
    id = first->first;
    const uint32_t last = first->second;
    free_ranges_.erase(first);
    if (id < last) free_ranges_.emplace(id + 1, last);
  } else {
    if (next_id_ == UINT32_MAX) throw std::bad_alloc();
    id = next_id_++;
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
  while (clusters_.at(root).parent != root) root = clusters_.at(root).parent;
  while (clusters_.at(id).parent != root) {  // path compression
    Cluster& c = clusters_.at(id);
    const uint32_t next = c.parent;
    c.parent = root;
    id = next;
  }
  return root;
}

uint32_t ClusterIndex::findConst(uint32_t id) const {
  while (clusters_.at(id).parent != id) id = clusters_.at(id).parent;
  return id;
}

uint32_t ClusterIndex::unite(uint32_t a, uint32_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return a;
  // Union by size; equal sizes keep the smaller id, so the result does not
  // depend on the order of the arguments.
  const size_t sa = clusters_.at(a).members.size(), sb = clusters_.at(b).members.size();
  if (sb > sa || (sb == sa && b < a)) std::swap(a, b);
  Cluster& root = clusters_.at(a);
  Cluster& absorbed = clusters_.at(b);
  root.members.insert(root.members.end(), absorbed.members.begin(), absorbed.members.end());
  absorbed.members.clear();
  absorbed.members.shrink_to_fit();
  absorbed.parent = a;
  --live_roots_;
  absorbed_.push_back(b);
  return a;
}

void ClusterIndex::freeId(uint32_t id) {
  clusters_.erase(id);
  if (id + 1 == next_id_) {
    // The top id: lower the high-water mark past any free ranges below it.
    --next_id_;
    while (!free_ranges_.empty()) {
      auto last = std::prev(free_ranges_.end());
      if (last->second + 1 != next_id_) break;
      next_id_ = last->first;
      free_ranges_.erase(last);
    }
    return;
  }
  // Insert [id, id] merging with its neighbours.
  uint32_t first = id, last = id;
  auto next = free_ranges_.lower_bound(id);
  if (next != free_ranges_.end() && next->first == id + 1) {
    last = next->second;
    next = free_ranges_.erase(next);
  }
  if (next != free_ranges_.begin()) {
    auto prev = std::prev(next);
    if (prev->second + 1 == id) {
      first = prev->first;
      free_ranges_.erase(prev);
    }
  }
  free_ranges_.emplace(first, last);
}

void ClusterIndex::release(uint32_t id) {
  auto it = clusters_.find(id);
  if (it == clusters_.end() || !it->second.live) return;
  if (it->second.parent == id) --live_roots_;
  freeId(id);
}

void ClusterIndex::addMember(uint32_t root, const octomap::OcTreeKey& key) {
  clusters_.at(root).members.push_back(key);
}

bool ClusterIndex::removeMember(uint32_t root, const octomap::OcTreeKey& key) {
  auto& m = clusters_.at(root).members;
  auto it = std::find(m.begin(), m.end(), key);
  if (it == m.end()) return false;
  *it = m.back();
  m.pop_back();
  return true;
}

void ClusterIndex::canonicalize() {
  for (uint32_t id : absorbed_) freeId(id);
  absorbed_.clear();
}

size_t ClusterIndex::largestClusterSize() const {
  size_t best = 0;
  for (const auto& [id, c] : clusters_)
    if (c.live && c.parent == id) best = std::max(best, c.members.size());
  return best;
}

size_t ClusterIndex::memoryUsage() const {
  size_t bytes = clusters_.size() * (sizeof(Cluster) + 2 * sizeof(void*) + sizeof(uint32_t)) +
                 clusters_.bucket_count() * sizeof(void*) + free_ranges_.size() * 48;
  for (const auto& [id, c] : clusters_) bytes += c.members.capacity() * sizeof(octomap::OcTreeKey);
  return bytes;
}

void ClusterIndex::clear() { *this = ClusterIndex(); }

ClusterIndex::Snapshot ClusterIndex::snapshot() const {
  Snapshot s;
  s.id_capacity = next_id_;
  for (const auto& [id, c] : clusters_)
    if (c.live && c.parent == id) s.live.push_back({id, c.label, c.instance});
  std::sort(s.live.begin(), s.live.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return s;
}

void ClusterIndex::restore(const Snapshot& s) {
  ClusterIndex fresh;
  uint32_t expected = 1;  // the free ranges are the gaps between live ids
  for (const auto& e : s.live) {
    if (e.id == 0 || e.id < expected) throw std::invalid_argument("invalid or repeated cluster id");
    if (e.id > expected) fresh.free_ranges_.emplace(expected, e.id - 1);
    Cluster& c = fresh.clusters_[e.id];
    c.parent = e.id;
    c.live = true;
    c.label = e.label;
    c.instance = e.instance;
    ++fresh.live_roots_;
    expected = e.id + 1;
  }
  if (s.id_capacity != expected)
    throw std::invalid_argument("cluster id capacity does not follow the largest live id");
  fresh.next_id_ = expected;
  *this = std::move(fresh);
}

}  // namespace cndt
