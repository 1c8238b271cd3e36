#include "NdtUpdate.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>

#include "CellGaussian.h"
#include "ClusterUpdate.h"
#include "PassEvidence.h"
#include "RadixSort.h"
#include "StageTimer.h"
#include "TreeInternals.h"
#include "UpdateTuning.h"
#include "cndt_octomap/NdtMoments.h"
#include "cndt_octomap/RayTraversal.h"

namespace cndt {
namespace {

using detail::fromFixed;
using detail::logit;
using detail::PassResult;
using detail::passEvidence;
using detail::toFixed;
using detail::zeroPassDistance;

double maxPointsPerCell(const LocalNdtGrid& grid) {
  uint32_t n = 0;
  for (const LocalNdtCell& c : grid.cells) n = std::max(n, c.count);
  return n;
}

}  // namespace

NdtUpdate::NdtUpdate(ClusteredNdtOcTree& tree) : tree_(tree), updates_(tree.internals_->updates) {}

using BlockMap = detail::ScanBlockMap<TraversalEntry>;

// ---- step 2: rays ---------------------------------------------------------------

namespace {

// Casts the rays of a range of local cells into one thread's table. Each
// voxel is classified once per thread, on its first visit: no Gaussian
// (misses are counted as points), or a payload cell / scan Gaussian with its
// own pass record. Later visits cost one lookup.
struct RayCaster {
  const NdtSensorModel& model;
  const LocalNdtGrid& grid;
  const detail::CellIndex& index;
  const std::vector<ScanGaussian>& scan_gaussians;
  const detail::BlockMaskedMap<uint32_t>& scan_gaussian_of;
  Eigen::Vector3d origin;
  octomap::OcTreeKey origin_key;
  double resolution;
  double zero_pass_beyond;  // zeroPassDistance for the scan's largest local cell

  // A ray's walk tracks its block and its voxel's place in the block as it
  // steps (RayStepper takes the steps traverseRayKeys takes), so a step
  // within a block costs a few bit operations and the table is probed
  // only when the ray crosses into another block, about every fourth step.
  void cast(size_t begin, size_t end, RayScratch& local) const {
    for (size_t i = begin; i < end; ++i) {
      const LocalNdtCell& c = grid.cells[i];
      const Eigen::Vector3d dir_full = c.mean - origin;
      const double length = dir_full.norm();
      if (!(length > 1e-9)) continue;
      const Eigen::Vector3d dir = dir_full / length;
      RayStepper walk(origin_key, c.key, origin, c.mean, resolution);
      local.traversed += walk.remaining();
      if (walk.remaining() == 0) continue;
      octomap::OcTreeKey key = origin_key;
      BlockMap::Block* block = &blockOf(detail::blockKeyOf(key), local);
      unsigned v = detail::voxelInBlock(key);
      for (;;) {
        visit(&entryOf(*block, v, key, local), c, dir, length, local);
        const int axis = walk.nextAxis();
        const int step = walk.step(axis);
        walk.advance(axis);
        if (walk.remaining() == 0) break;
        key[axis] = static_cast<octomap::key_type>(key[axis] + step);
        v = detail::stepInBlock(v, axis, step > 0);
        if ((key[axis] & 3u) == (step > 0 ? 0u : 3u)) block = &blockOf(detail::blockKeyOf(key), local);
      }
    }
  }

  BlockMap::Block& blockOf(uint64_t block_key, RayScratch& local) const {
    if (block_key != local.last_block_key || !local.last_block) {
      bool created = false;
      BlockMap::Block& b = local.map.block(block_key, created);
      // The voxels that may hold a payload or a scan Gaussian: only these
      // need the lookups of entryOf on their first visit.
      if (created) b.marked = index.blockMask(block_key) | scan_gaussian_of.blockMask(block_key);
      local.last_block = &b;
      local.last_block_key = block_key;
    }
    return *local.last_block;
  }

  // Voxel v of `block`, which is `key`.
  TraversalEntry& entryOf(BlockMap::Block& block, unsigned v, const octomap::OcTreeKey& key,
                          RayScratch& local) const {
    TraversalEntry& entry = block.entries[v];
    if (!((block.visited >> v) & 1u)) {
      block.visited |= uint64_t{1} << v;
      entry.state = -1;
      if (!((block.marked >> v) & 1u)) return entry;
      const uint64_t packed = detail::packKey(key);
      auto* const* node = index.find(packed);
      const uint32_t* scan_g = scan_gaussians.empty() ? nullptr : scan_gaussian_of.find(packed);
      if (node || scan_g) {
        entry.state = static_cast<int32_t>(local.passes.size());
        local.passes.push_back({node ? *node : nullptr, scan_g ? static_cast<int32_t>(*scan_g) : 0});
      }
    }
    return entry;
  }

  void visit(TraversalEntry* entry, const LocalNdtCell& c, const Eigen::Vector3d& dir, double length,
             RayScratch& local) const {
    if (!entry->hasPass()) {
      entry->state -= static_cast<int32_t>(c.count);
      return;
    }
    PassRecord& rec = local.passes[static_cast<size_t>(entry->state)];
    const NdtCell* cell = rec.node ? rec.node->payload() : nullptr;
    const double n = c.count;
    PassResult pass;
    if (cell && cell->gaussian_valid)
      pass = passEvidence(model, cell->moments.meanVector(), unpackSymmetric(cell->inverse_covariance), origin,
                          dir, length, n, zero_pass_beyond);
    else if (rec.scan_gaussian > 0)
      pass = passEvidence(model, grid.cells[rec.scan_gaussian - 1].mean,
                          scan_gaussians[rec.scan_gaussian - 1].inverse, origin, dir, length, n, zero_pass_beyond);
    else {
      rec.miss_points += static_cast<uint32_t>(c.count);  // a payload cell without a valid Gaussian
      return;
    }
    if (!pass.counted) return;
    if (pass.decisive) {
      rec.decisive_fx += toFixed(pass.log_odds);
      ++rec.decisive_rays;
    } else {
      rec.pass_fx += toFixed(pass.log_odds);
    }
  }
};

void resetRayScratch(RayScratch& s) {
  s.map.newScan();
  s.passes.clear();
  s.traversed = 0;
  s.last_block = nullptr;
}

// A thread's blocks in Morton order of the block, sorted on that thread;
// step 3 merges the threads' tables in collectCellEvidence.
void sortRayBlocks(RayScratch& s) {
  s.block_order.clear();
  s.map.forEachBlock([&](const BlockMap::Block& b) {
    s.block_order.push_back({mortonCode(detail::unpackKey(b.key)), &b});
  });
  detail::radixSortByKey(s.block_order, s.block_order_scratch,
                         [](const RayScratch::BlockRef& r) { return r.morton; }, 42);
}

}  // namespace

// The scan's own Gaussians, for cells the map has no Gaussian of yet (a ray
// through a cell with one uses the map's): one slot per local cell, the
// inverses computed on the tree's threads.
void NdtUpdate::prepareScanGaussians(const LocalNdtGrid& grid, detail::BlockMaskedMap<uint32_t>& scan_gaussian_of) {
  const NdtSensorModel& model = tree_.sensor_model_;
  const auto& index = tree_.internals_->cells;
  std::vector<ScanGaussian>& scan_gaussians = tree_.internals_->scan_gaussians;
  scan_gaussians.resize(grid.cells.size());
  constexpr size_t kBlock = tuning::kScanGaussiansPerTask;
  const size_t blocks = (grid.cells.size() + kBlock - 1) / kBlock;
  parallelFor(blocks, 1, [&](size_t b) {
    for (size_t i = b * kBlock; i < std::min(grid.cells.size(), (b + 1) * kBlock); ++i) {
      const LocalNdtCell& c = grid.cells[i];
      ScanGaussian& g = scan_gaussians[i];
      g.valid = false;
      if (c.count < model.min_points_for_gaussian) continue;
      auto* const* node = index.find(detail::packKey(c.key));
      if (node && (*node)->payload()->gaussian_valid) continue;
      g.valid = regularizedInverseCovariance(c.scatter / (c.count - 1.0), model.eigenvalue_ratio, g.inverse);
    }
  });
  for (size_t i = 0; i < grid.cells.size(); ++i)
    if (scan_gaussians[i].valid)
      scan_gaussian_of.insert(detail::packKey(grid.cells[i].key), static_cast<uint32_t>(i + 1));
}

void NdtUpdate::castRays(const LocalNdtGrid& grid, const octomap::point3d& origin_pt) {
  auto& internals = *tree_.internals_;
  internals.ray_tables.clear();
  octomap::OcTreeKey origin_key;
  if (!tree_.coordToKeyChecked(origin_pt, origin_key)) return;  // origin outside the key space
  const NdtSensorModel& model = tree_.sensor_model_;
  internals.scan_gaussians.clear();
  detail::BlockMaskedMap<uint32_t> scan_gaussian_of(
      model.judge_new_cells_by_scan_gaussian ? grid.cells.size() + 16 : 16);
  if (model.judge_new_cells_by_scan_gaussian) prepareScanGaussians(grid, scan_gaussian_of);
  const RayCaster caster{model,
                         grid,
                         internals.cells,
                         internals.scan_gaussians,
                         scan_gaussian_of,
                         Eigen::Vector3d(origin_pt.x(), origin_pt.y(), origin_pt.z()),
                         origin_key,
                         tree_.getResolution(),
                         zeroPassDistance(model, maxPointsPerCell(grid))};
  std::vector<RayScratch*> used;
  if (tree_.threads_ <= 1 || grid.cells.size() < tuning::kSerialRayCells) {
    RayScratch& local = internals.serial_rays;
    resetRayScratch(local);
    caster.cast(0, grid.cells.size(), local);
    used.push_back(&local);
  } else {
    for (RayScratch& s : internals.thread_rays) resetRayScratch(s);
    internals.arena(tree_.threads_).execute([&] {
      tbb::parallel_for(tbb::blocked_range<size_t>(0, grid.cells.size(), tuning::kRayCellsPerTask),
                        [&](const tbb::blocked_range<size_t>& r) {
                          caster.cast(r.begin(), r.end(), internals.thread_rays.local());
                        });
    });
    for (RayScratch& s : internals.thread_rays)
      if (s.traversed > 0) used.push_back(&s);
  }
  parallelFor(used.size(), 1, [&](size_t i) { sortRayBlocks(*used[i]); });
  for (RayScratch* s : used) {
    stats_.traversed_cells += s->traversed;
    internals.ray_tables.push_back(s);
  }
}

// ---- step 3: one update per touched cell, Morton order ------------------------------

namespace {

// A position in one thread's table walked in Morton order: voxel v of block
// b of its sorted blocks, as b * 64 + v. Every listed block has at least one
// visited voxel (a block is created by a visit).
class TableCursor {
 public:
  static constexpr unsigned kBits = 6;  // 64 voxels a block
  explicit TableCursor(const RayScratch& t) : t_(&t), end_(t.block_order.size() << kBits) {}

  /// The first visited voxel with a Morton code >= m.
  size_t lowerBound(uint64_t m) const {
    const auto& blocks = t_->block_order;
    const auto it = std::lower_bound(blocks.begin(), blocks.end(), m >> kBits,
                                     [](const RayScratch::BlockRef& r, uint64_t v) { return r.morton < v; });
    const size_t b = static_cast<size_t>(it - blocks.begin());
    const bool same = b < blocks.size() && blocks[b].morton == (m >> kBits);
    return visitedFrom((b << kBits) + (same ? (m & 63u) : 0u));
  }
  /// The first visited voxel at or after pos (end() if none).
  size_t visitedFrom(size_t pos) const {
    size_t b = pos >> kBits;
    if (b >= t_->block_order.size()) return end_;
    const uint64_t left = t_->block_order[b].block->visited & (~uint64_t{0} << (pos & 63u));
    if (left) return (b << kBits) + static_cast<size_t>(__builtin_ctzll(left));
    if (++b == t_->block_order.size()) return end_;
    prefetch(b + kPrefetchAhead);
    return (b << kBits) + static_cast<size_t>(__builtin_ctzll(t_->block_order[b].block->visited));
  }
  size_t end() const { return end_; }
  uint64_t blockMorton(size_t b) const { return t_->block_order[b].morton; }
  uint64_t blockVisited(size_t b) const { return t_->block_order[b].block->visited; }
  uint64_t morton(size_t pos) const { return (t_->block_order[pos >> kBits].morton << kBits) | (pos & 63u); }
  const TraversalEntry& entry(size_t pos) const { return t_->block_order[pos >> kBits].block->entries[pos & 63u]; }
  const PassRecord* pass(const TraversalEntry& e) const {
    return e.hasPass() ? &t_->passes[static_cast<size_t>(e.state)] : nullptr;
  }
  octomap::OcTreeKey key(size_t pos) const {
    return detail::keyInBlock(t_->block_order[pos >> kBits].block->key, static_cast<unsigned>(pos & 63u));
  }

 private:
  // The blocks lie in the pool in the order the rays reached them, so the
  // walk in Morton order jumps about memory: the block a few steps ahead is
  // fetched while this one is read.
  static constexpr size_t kPrefetchAhead = 4;
  void prefetch(size_t b) const {
    if (b >= t_->block_order.size()) return;
    const char* p = reinterpret_cast<const char*>(t_->block_order[b].block);
    for (size_t line = 0; line < sizeof(BlockMap::Block); line += 64) __builtin_prefetch(p + line);
  }

  const RayScratch* t_;
  size_t end_;
};

// One Morton range of step 3: the threads' ray tables over the range merged
// with its local cells (the hits), one CellUpdate per cell, in order.
struct EvidenceMerge {
  const LocalNdtGrid& grid;
  const std::vector<TableCursor>& tables;   // per thread that cast rays
  const std::vector<uint64_t>& cell_morton;  // of the local cells
  const detail::CellIndex& index;
  double logit_hit, logit_miss;

  // Where the range [m_first, m_next) starts and ends in every table and in
  // the local cells.
  struct Range {
    std::vector<size_t> e, e_end;
    size_t c = 0, c_end = 0;
  };
  Range range(uint64_t m_first, uint64_t m_next, bool last) const {
    Range r;
    r.e.resize(tables.size());
    r.e_end.resize(tables.size());
    for (size_t l = 0; l < tables.size(); ++l) {
      r.e[l] = tables[l].lowerBound(m_first);
      r.e_end[l] = last ? tables[l].end() : tables[l].lowerBound(m_next);
    }
    auto cellBound = [&](uint64_t m) {
      return static_cast<size_t>(std::lower_bound(cell_morton.begin(), cell_morton.end(), m) - cell_morton.begin());
    };
    r.c = cellBound(m_first);
    r.c_end = last ? grid.cells.size() : cellBound(m_next);
    return r;
  }

  // The smallest Morton code left in the range, or ~0 when it is done
  // (48-bit codes: never a real one).
  uint64_t next(const Range& r) const {
    uint64_t m = r.c < r.c_end ? cell_morton[r.c] : ~0ull;
    for (size_t l = 0; l < tables.size(); ++l)
      if (r.e[l] < r.e_end[l]) m = std::min(m, tables[l].morton(r.e[l]));
    return m;
  }

  /// Calls emit(update) for every cell of the range, in Morton order.
  template <typename Emit>
  void mergeRange(Range r, Emit&& emit) const {
    for (uint64_t m = next(r); m != ~0ull; m = next(r)) emit(cellUpdate(m, r));
  }
  /// The number of cells of a range whose bounds are whole blocks (what
  /// mergeRange would emit), block by block: the voxels of the union of the
  /// tables' visited bits, and the local cells outside it.
  size_t countRange(Range r) const {
    std::vector<size_t> b(tables.size()), b_end(tables.size());
    for (size_t l = 0; l < tables.size(); ++l) {
      b[l] = r.e[l] >> TableCursor::kBits;
      b_end[l] = r.e_end[l] >> TableCursor::kBits;  // the block of e_end is the next range's
    }
    size_t n = 0;
    for (;;) {
      // The next block of any table or of the local cells, in Morton order.
      uint64_t block = r.c < r.c_end ? cell_morton[r.c] >> TableCursor::kBits : ~0ull;
      for (size_t l = 0; l < tables.size(); ++l)
        if (b[l] < b_end[l]) block = std::min(block, tables[l].blockMorton(b[l]));
      if (block == ~0ull) return n;
      uint64_t visited = 0;
      for (size_t l = 0; l < tables.size(); ++l)
        if (b[l] < b_end[l] && tables[l].blockMorton(b[l]) == block) visited |= tables[l].blockVisited(b[l]++);
      n += static_cast<size_t>(__builtin_popcountll(visited));
      for (; r.c < r.c_end && (cell_morton[r.c] >> TableCursor::kBits) == block; ++r.c)
        n += ((visited >> (cell_morton[r.c] & 63u)) & 1u) ? 0 : 1;
    }
  }

  // The update of the cell with Morton code m; advances the table cursors
  // and the local-cell cursor past it.
  CellUpdate cellUpdate(uint64_t m, Range& r) const {
    CellUpdate u;
    u.morton = m;
    int64_t pass_fx = 0, decisive_fx = 0;
    uint64_t miss_points = 0;
    bool have_node = false;
    // Integer sums: the same whichever thread saw which part of a cell.
    for (size_t l = 0; l < tables.size(); ++l) {
      const TableCursor& t = tables[l];
      if (r.e[l] == r.e_end[l] || t.morton(r.e[l]) != m) continue;
      const TraversalEntry& e = t.entry(r.e[l]);
      u.key = t.key(r.e[l]);
      r.e[l] = t.visitedFrom(r.e[l] + 1);
      if (const PassRecord* p = t.pass(e)) {
        miss_points += p->miss_points;
        pass_fx += p->pass_fx;
        decisive_fx += p->decisive_fx;
        u.decisive_rays += p->decisive_rays;
        if (p->node) u.node = p->node;
      } else {
        miss_points += e.missPoints();
      }
      have_node = true;  // the ray step looked the cell up
    }
    if (r.c < r.c_end && cell_morton[r.c] == m) {
      u.key = grid.cells[r.c].key;
      u.local_cell = static_cast<int32_t>(r.c);
      u.hit_log_odds = static_cast<float>(grid.cells[r.c].count * logit_hit);
      ++r.c;
    }
    if (!have_node) {
      auto* const* node = index.find(detail::packKey(u.key));
      u.node = node ? *node : nullptr;
    }
    u.other_log_odds = static_cast<float>(fromFixed(pass_fx) + static_cast<double>(miss_points) * logit_miss);
    u.decisive_log_odds = static_cast<float>(fromFixed(decisive_fx));
    return u;
  }
};

}  // namespace

void NdtUpdate::collectCellEvidence(const LocalNdtGrid& grid) {
  const NdtSensorModel& model = tree_.sensor_model_;
  // The ray table of every thread that cast rays, each walked in Morton
  // order; a cell appears at most once per table.
  std::vector<TableCursor> tables;
  for (const RayScratch* t : tree_.internals_->ray_tables) tables.emplace_back(*t);
  std::vector<uint64_t> cell_morton(grid.cells.size());
  for (size_t c = 0; c < grid.cells.size(); ++c) cell_morton[c] = mortonCode(grid.cells[c].key);
  const EvidenceMerge merge{grid, tables, cell_morton, tree_.internals_->cells, logit(model.prob_hit),
                            logit(model.prob_miss)};

  // The updates the cluster step reads, listed here so that it need not
  // scan the whole list (almost all of it is free space).
  std::vector<uint32_t>& notable = tree_.internals_->notable_updates;
  notable.clear();
  auto isNotable = [](const CellUpdate& u) { return u.node || u.local_cell >= 0; };

  // One thread: a single pass straight into the list.
  if (tree_.threads_ <= 1) {
    const EvidenceMerge::Range all = merge.range(0, ~0ull, true);
    updates_.clear();
    detail::reserveWithHeadroom(updates_, merge.countRange(all));
    merge.mergeRange(all, [&](const CellUpdate& u) {
      if (isNotable(u)) notable.push_back(static_cast<uint32_t>(updates_.size()));
      updates_.push_back(u);
    });
    return;
  }
  // Parts: Morton ranges [m_begin[p], m_begin[p + 1]), bounded by quantiles
  // of the longest table; concatenated in order, the parts are sorted. Each
  // part is counted first, then written in place, so the list is built
  // once, without a copy per part.
  const size_t parts = tuning::kPartsPerThread * tree_.threads_;
  std::vector<uint64_t> m_begin(parts + 1, ~0ull);
  m_begin[0] = 0;
  const RayScratch* longest = nullptr;
  for (const RayScratch* t : tree_.internals_->ray_tables)
    if (!longest || t->block_order.size() > longest->block_order.size()) longest = t;
  for (size_t p = 1; p < parts; ++p)
    m_begin[p] = longest && !longest->block_order.empty()
                     ? longest->block_order[p * longest->block_order.size() / parts].morton << TableCursor::kBits
                     : ~0ull;
  std::vector<EvidenceMerge::Range> ranges(parts);
  std::vector<size_t> sizes(parts, 0);
  parallelFor(parts, 1, [&](size_t p) {
    ranges[p] = merge.range(m_begin[p], m_begin[p + 1], p + 1 == parts);
    sizes[p] = merge.countRange(ranges[p]);
  });
  std::vector<size_t> offset(parts + 1, 0);
  for (size_t p = 0; p < parts; ++p) offset[p + 1] = offset[p] + sizes[p];
  // Every slot is overwritten, so only slots beyond the last scan's are
  // initialised (clearing first would write the whole list twice).
  if (updates_.capacity() < offset.back()) {
    updates_.clear();
    detail::reserveWithHeadroom(updates_, offset.back());
  }
  updates_.resize(offset.back());
  std::vector<std::vector<uint32_t>> part_notable(parts);
  parallelFor(parts, 1, [&](size_t p) {
    CellUpdate* out = updates_.data() + offset[p];
    merge.mergeRange(ranges[p], [&](const CellUpdate& u) {
      if (isNotable(u)) part_notable[p].push_back(static_cast<uint32_t>(out - updates_.data()));
      *out++ = u;
    });
  });
  for (const std::vector<uint32_t>& n : part_notable) notable.insert(notable.end(), n.begin(), n.end());
}

const CellUpdate* findCellUpdate(const std::vector<CellUpdate>& updates, const octomap::OcTreeKey& key) {
  const uint64_t m = mortonCode(key);
  auto it = std::lower_bound(updates.begin(), updates.end(), m,
                             [](const CellUpdate& u, uint64_t v) { return u.morton < v; });
  return (it != updates.end() && it->morton == m) ? &*it : nullptr;
}

// ---- step 5: the write to the tree, one depth-first walk ----------------------------

void NdtUpdate::refreshAllGaussians(ClusteredNdtOcTree& tree) {
  tree.internals_->cells.forEach([&](uint64_t, ClusteredNdtOcTreeNode* node) {
    detail::refreshCellGaussian(tree.sensor_model_, *node->payload());
  });
}

void NdtUpdate::mergeHit(NdtCell& cell, const LocalNdtCell& local) const {
  const NdtSensorModel& model = tree_.sensor_model_;
  const double old_count = cell.moments.count;
  cell.moments.merge(local.count, local.mean, local.scatter, model.max_point_count);
  // Labels forget at the rate the moments do, so p(l | points) describes
  // the same points as the Gaussian.
  const double expected = old_count + local.count;
  if (expected > model.max_point_count && old_count > 0.0) {
    const double kept = std::max(0.0, model.max_point_count - local.count);
    cell.labels.scale(static_cast<float>(kept / old_count));
  }
  for (const auto& [label, points] : local.labels) cell.labels.add(label, static_cast<float>(points));
  detail::refreshCellGaussian(model, cell);
}

// What one part of the tree walk changed beyond its own nodes; merged (in
// Morton order of the parts) once the parallel walk is done, so that the
// cell index and the cluster index see a fixed sequence of changes.
struct NdtUpdate::ApplyResult {
  int64_t nodes_created = 0, nodes_deleted = 0;
  size_t updated_cells = 0;
  std::vector<std::pair<uint64_t, ClusteredNdtOcTreeNode*>> new_cells;  // payload created
  std::vector<std::pair<uint64_t, uint32_t>> cleared_cells;  // payload cleared: key, cluster id
};

ClusteredNdtOcTreeNode* NdtUpdate::createChild(ClusteredNdtOcTreeNode* node, unsigned i,
                                               ApplyResult& r) {
  if (!node->children) {
    node->children = new octomap::AbstractOcTreeNode*[8];
    for (unsigned k = 0; k < 8; ++k) node->children[k] = nullptr;
  }
  auto* child = new ClusteredNdtOcTreeNode();
  node->children[i] = child;
  ++r.nodes_created;
  return child;
}

bool NdtUpdate::pruneChildren(ClusteredNdtOcTreeNode* node, ApplyResult& r) {
  if (!tree_.isNodeCollapsible(node)) return false;  // only payload-free leaves collapse
  node->copyData(*tree_.getNodeChild(node, 0));
  for (unsigned i = 0; i < 8; ++i) delete static_cast<ClusteredNdtOcTreeNode*>(node->children[i]);
  delete[] node->children;
  node->children = nullptr;
  r.nodes_deleted += 8;
  return true;
}

void NdtUpdate::clearCell(ClusteredNdtOcTreeNode& node, const CellUpdate& u, ApplyResult& r) {
  r.cleared_cells.emplace_back(detail::packKey(u.key), node.payload()->cluster);
  node.clearPayload();
}

namespace {

// OctoMap's updateNodeLogOdds: add, then clamp (in float, as OcTree does).
float updatedLogOdds(float before, const CellUpdate& u, double lo, double hi) {
  float value = before + u.own_weight * u.ownLogOdds() + u.shared_log_odds;
  if (value < lo) value = static_cast<float>(lo);
  if (value > hi) value = static_cast<float>(hi);
  return value;
}

}  // namespace

inline std::pair<double, double> NdtUpdate::clampBounds(Clamp clamp) const {
  if (clamp == Clamp::Ndt) return {tree_.sensor_model_.clamp_min_log_odds, tree_.sensor_model_.clamp_max_log_odds};
  return {static_cast<double>(tree_.clamping_thres_min), static_cast<double>(tree_.clamping_thres_max)};
}

// A leaf without a payload and without a hit only changes its log-odds
// (applyLeaf), so these updates change nothing when none moves the value.
bool NdtUpdate::updatesLeaveAsIs(const ClusteredNdtOcTreeNode& node, const CellUpdate* begin,
                                 const CellUpdate* end, Clamp clamp) const {
  if (node.hasPayload()) return false;
  const auto [lo, hi] = clampBounds(clamp);
  const float value = node.getLogOdds();
  for (const CellUpdate* u = begin; u != end; ++u)
    if (u->local_cell >= 0 || updatedLogOdds(value, *u, lo, hi) != value) return false;
  return true;
}

void NdtUpdate::applyLeaf(ClusteredNdtOcTreeNode& node, const CellUpdate& u,
                          const LocalNdtGrid& grid, Clamp clamp, ApplyResult& r) {
  const auto [lo, hi] = clampBounds(clamp);
  const float before = node.getLogOdds();
  const float value = updatedLogOdds(before, u, lo, hi);
  node.setLogOdds(value);
  if (value != before) ++r.updated_cells;

  const bool occupied = tree_.isNodeOccupied(node);
  const double gamma = tree_.clustering_.evidence_decay;
  NdtCell* cell = node.payload();
  const bool created = u.local_cell >= 0 && occupied && !cell;
  if (u.local_cell >= 0 && occupied) {
    if (!cell) {
      cell = &node.ensurePayload();
      r.new_cells.emplace_back(detail::packKey(u.key), &node);
    }
    mergeHit(*cell, grid.cells[u.local_cell]);
  }
  // Recent evidence counts: a hit, or a decisive pass
  // without a hit. Members got theirs from the cluster step already.
  if (cell && u.counts_given) {
    cell->hits = u.new_hits;
    cell->passes = u.new_passes;
  } else if (cell && u.local_cell >= 0 && occupied) {
    cell->hits = static_cast<float>(created ? 1.0 : gamma * cell->hits + 1.0);
    cell->passes = static_cast<float>(created ? 0.0 : gamma * cell->passes);
  } else if (cell && u.local_cell < 0 && u.decisive_rays > 0) {
    cell->passes = static_cast<float>(gamma * cell->passes + 1.0);
    cell->hits = static_cast<float>(gamma * cell->hits);
  }
  if (cell && !occupied) {
    // Rule 2: a vacated member stays as a ghost (Gaussian and membership
    // kept) while its cluster may still have occupied members; the cluster
    // step clears ghosts once none remains. Everything else follows NDT-OM
    // step 5: a free cell holds no Gaussian, labels or evidence.
    const bool ghost = cell->cluster != 0 && clusteringActive(tree_) && tree_.clustering_.keep_ghosts;
    if (!ghost) clearCell(node, u, r);
  }
}

void NdtUpdate::applyRecurs(ClusteredNdtOcTreeNode* node, unsigned depth, bool just_created,
                            CellUpdate* begin, CellUpdate* end, const LocalNdtGrid& grid,
                            Clamp clamp, ApplyResult& r, std::vector<ApplyTask>* split,
                            size_t split_size, std::vector<ClusteredNdtOcTreeNode*>* top) {
  const unsigned tree_depth = tree_.tree_depth;
  if (depth == tree_depth) {
    applyLeaf(*node, *begin, grid, clamp, r);
    return;
  }
  // A pruned node (a leaf above the finest depth) that none of its updates
  // would change: expanding it would give eight equal children that prune
  // back into it, so it is left as it is. Free space at the free clamp,
  // crossed again by the scan's rays, is most of the updates.
  if (!just_created && !tree_.nodeHasChildren(node) && updatesLeaveAsIs(*node, begin, end, clamp)) return;
  // Splitting for the parallel walk: ranges small enough become tasks; the
  // nodes above them are finished afterwards, bottom-up (`top`, post-order).
  if (split && (static_cast<size_t>(end - begin) <= split_size || depth + tuning::kWalkTaskLevels >= tree_depth)) {
    split->push_back({node, depth, just_created, begin, end});
    return;
  }
  const unsigned shift = 3u * (tree_depth - 1u - depth);
  for (CellUpdate* it = begin; it != end;) {
    const unsigned child = static_cast<unsigned>((it->morton >> shift) & 7u);
    // The range is sorted, so the child's updates end where the child index
    // changes: a binary search for long ranges (near the root), a scan for
    // short ones.
    auto sameChild = [&](const CellUpdate& u) { return ((u.morton >> shift) & 7u) == child; };
    CellUpdate* next;
    if (end - it > tuning::kLinearChildScan) {
      next = std::partition_point(it + 1, end, sameChild);
    } else {
      next = it + 1;
      while (next != end && sameChild(*next)) ++next;
    }
    bool created = false;
    if (!tree_.nodeChildExists(node, child)) {
      if (!tree_.nodeHasChildren(node) && !just_created) {
        // A pruned node: its children inherit its value (it holds no payload).
        for (unsigned k = 0; k < 8; ++k) createChild(node, k, r)->copyData(*node);
      } else {
        createChild(node, child, r);
        created = true;
      }
    }
    applyRecurs(tree_.getNodeChild(node, child), depth + 1, created, it, next, grid, clamp, r,
                split, split_size, top);
    it = next;
  }
  if (split) {
    top->push_back(node);
    return;
  }
  if (!pruneChildren(node, r)) node->updateOccupancyChildren();
}

void NdtUpdate::writeToTree(const LocalNdtGrid& grid, Clamp clamp) {
  applyList(updates_, grid, clamp);
  // Cluster members updated through their cluster alone: a second walk.
  // Their leaves hold payloads, so the first walk pruned none of their
  // ancestors, and every node both walks touch is settled bottom-up again
  // here: the tree is the one a single walk over both lists would give.
  std::vector<CellUpdate>& via = tree_.internals_->via_cluster_updates;
  applyList(via, grid, clamp);
  via.clear();
}

void NdtUpdate::applyList(std::vector<CellUpdate>& list, const LocalNdtGrid& grid, Clamp clamp) {
  if (list.empty()) return;
  bool created_root = false;
  if (!tree_.root) {
    tree_.root = new ClusteredNdtOcTreeNode();
    ++tree_.tree_size;
    created_root = true;
  }
  CellUpdate* begin = list.data();
  CellUpdate* end = begin + list.size();
  std::vector<ApplyResult> results(1);
  if (tree_.threads_ <= 1 || list.size() < tuning::kSerialUpdates) {
    applyRecurs(tree_.root, 0, created_root, begin, end, grid, clamp, results[0]);
  } else {
    // Disjoint subtrees in parallel; a subtree's nodes are touched by its
    // task only, and what reaches beyond them waits in its ApplyResult.
    std::vector<ApplyTask> tasks;
    std::vector<ClusteredNdtOcTreeNode*> top;
    const size_t split_size = std::max<size_t>(tuning::kMinUpdatesPerWalkTask,
                                               list.size() / (tuning::kWalkTasksPerThread * tree_.threads_));
    applyRecurs(tree_.root, 0, created_root, begin, end, grid, clamp, results[0], &tasks,
                split_size, &top);
    results.resize(tasks.size() + 1);
    parallelFor(tasks.size(), 1, [&](size_t i) {
      const ApplyTask& t = tasks[i];
      applyRecurs(t.node, t.depth, t.just_created, t.begin, t.end, grid, clamp, results[i + 1]);
    });
    for (ClusteredNdtOcTreeNode* node : top)  // post-order: children first
      if (!pruneChildren(node, results[0])) node->updateOccupancyChildren();
  }
  // The cell index and the clusters learn of the changes in Morton order.
  auto& cells = tree_.internals_->cells;
  for (const ApplyResult& r : results) {
    tree_.tree_size = static_cast<size_t>(static_cast<int64_t>(tree_.tree_size) + r.nodes_created -
                                          r.nodes_deleted);
    stats_.updated_cells += r.updated_cells;
    for (const auto& [packed, node] : r.new_cells) cells.insert(packed, node);
    for (const auto& [packed, cluster] : r.cleared_cells) {
      cells.erase(packed);
      detail::leaveClusterOf(tree_.clusters_, cluster, detail::unpackKey(packed));
    }
  }
  tree_.size_changed = true;
}

void NdtUpdate::parallelFor(size_t n, size_t grain, const std::function<void(size_t)>& f) {
  if (tree_.threads_ <= 1 || n <= 1) {
    for (size_t i = 0; i < n; ++i) f(i);
    return;
  }
  tree_.internals_->arena(tree_.threads_).execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, grain), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t i = r.begin(); i != r.end(); ++i) f(i);
    });
  });
}

// ---- the pipelines -----------------------------------------------------------------

void NdtUpdate::run(const octomap::Pointcloud& points, const uint32_t* labels,
                    const octomap::point3d& origin, double maxrange) {
  {
    detail::StageTimer total(stats_.seconds_total);
    runSteps(points, labels, origin, maxrange);
  }
  tree_.last_stats_ = stats_;
}

// The steps of an NDT-OM / C-NDT-OM scan, in the order they run. Region
// growing (6) comes after the write to the tree (5), where the paper grows
// regions first: a cell the scan hits for the first time gets its payload
// (Gaussian, labels, evidence counts) and its occupancy only in step 5, so
// growing before it could join only cells of earlier scans, and a new
// object would wait a scan to form. Memberships and sharing (4) run on the
// clusters the earlier scans built.
void NdtUpdate::runSteps(const octomap::Pointcloud& points, const uint32_t* labels,
                         const octomap::point3d& origin, double maxrange) {
  LocalNdtGrid& grid = tree_.internals_->grid;
  {
    detail::StageTimer t(stats_.seconds_local_grid);
    buildScanGrid(points, labels, origin, maxrange, grid);  // 1. the scan's local NDT grid
  }
  {
    detail::StageTimer t(stats_.seconds_rays);
    castRays(grid, origin);  // 2. one ray per local cell, free evidence on its way
  }
  {
    detail::StageTimer t(stats_.seconds_gather);
    collectCellEvidence(grid);  // 3. one update per touched cell, in Morton order
  }
  ++tree_.scan_count_;
  const bool objects = clusteringActive(tree_);
  ClusterUpdate clusters(tree_,
                         {tree_.clusters_, tree_.internals_->cells, tree_.internals_->via_cluster_updates,
                          tree_.internals_->via_cluster_scratch},
                         updates_, tree_.internals_->notable_updates, grid, stats_,
                         [this](size_t n, const std::function<void(size_t)>& body) { parallelFor(n, 1, body); });
  if (objects) {
    detail::StageTimer t(stats_.seconds_clusters);
    clusters.updateMemberships();  // 4a. rule 3, evidence counts, memberships delta
    clusters.shareEvidence();      // 4b. every member's share of its object's evidence
  }
  {
    detail::StageTimer t(stats_.seconds_apply);
    writeToTree(grid, Clamp::Ndt);  // 5. log-odds, Gaussians, labels, free cells cleared
  }
  if (objects) {
    detail::StageTimer t(stats_.seconds_clusters);
    clusters.clearVacatedClusters();  // 6a. rule 2: ghosts of objects that left
    clusters.growClusters();          // 6b. region growing, canonical ids
  }
}

void NdtUpdate::buildScanGrid(const octomap::Pointcloud& points, const uint32_t* labels,
                              const octomap::point3d& origin, double maxrange, LocalNdtGrid& grid) {
  const NdtSensorModel& model = tree_.sensor_model_;
  LocalGridLimits limits;
  limits.min_range_m = model.min_range_m;
  limits.max_range_m = maxrange > 0.0 ? maxrange : model.max_range_m;
  buildLocalNdtGrid(points, labels, origin, tree_.getResolution(), limits,
                    [this](size_t n, const std::function<void(size_t)>& body) { parallelFor(n, 1, body); },
                    tree_.internals_->grid_workspace, grid);
  stats_.points_in = points.size();
  stats_.points_used = grid.points_used;
  stats_.points_skipped = grid.points_skipped;
  stats_.local_cells = grid.cells.size();
}

bool NdtUpdate::clusteringActive(const ClusteredNdtOcTree& tree) {
  return tree.mode_ == UpdateMode::ClusteredNdtOm && tree.clustering_.enabled &&
         tree.clustering_.w_cluster > 0.0;
}

}  // namespace cndt
