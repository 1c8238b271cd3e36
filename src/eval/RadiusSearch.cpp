#include "cndt_octomap/eval/RadiusSearch.h"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cndt::eval {
namespace {

uint64_t mix(uint64_t h) {  // splitmix64's finaliser
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}

uint64_t hashCell(int32_t x, int32_t y, int32_t z) {
  const uint64_t a = static_cast<uint32_t>(x), b = static_cast<uint32_t>(y), c = static_cast<uint32_t>(z);
  return mix(a ^ mix(b ^ mix(c)));
}

}  // namespace

RadiusSearch::RadiusSearch(double radius_m) : radius_(radius_m), inverse_(1.0 / radius_m) {
  if (!(radius_m > 0.0) || !std::isfinite(radius_m))
    throw std::invalid_argument("RadiusSearch: the radius must be a finite number > 0 (got " +
                                std::to_string(radius_m) + ")");
}

std::array<int32_t, 3> RadiusSearch::cellOf(double x, double y, double z) const {
  const double c[3] = {std::floor(x * inverse_), std::floor(y * inverse_), std::floor(z * inverse_)};
  // kEmpty and the neighbours of every cell stay representable.
  constexpr double lo = std::numeric_limits<int32_t>::min() + 2.0, hi = std::numeric_limits<int32_t>::max() - 2.0;
  for (double v : c)
    if (!(v >= lo && v <= hi))
      throw std::invalid_argument("RadiusSearch: a point at (" + std::to_string(x) + ", " + std::to_string(y) + ", " +
                                  std::to_string(z) + ") lies beyond the coordinate limit (or is not finite)");
  return {static_cast<int32_t>(c[0]), static_cast<int32_t>(c[1]), static_cast<int32_t>(c[2])};
}

void RadiusSearch::add(const octomap::point3d& point) {
  if (built_) throw std::logic_error("RadiusSearch::add after build()");
  cellOf(point.x(), point.y(), point.z());  // refuse now what build() could not place
  if (points_.size() >= std::numeric_limits<uint32_t>::max())
    throw std::invalid_argument("RadiusSearch: more than 2^32 - 1 points");
  points_.push_back({point.x(), point.y(), point.z()});
}

void RadiusSearch::add(const octomap::Pointcloud& points) {
  points_.reserve(points_.size() + points.size());
  for (size_t i = 0; i < points.size(); ++i) add(points[i]);
}

// Counting sort by cell through the hash table itself (no comparison sort):
// count the points of each cell, give each cell its run, scatter the points.
void RadiusSearch::build() {
  if (built_) return;
  const size_t n = points_.size();
  std::vector<std::array<int32_t, 3>> cells(n);
  for (size_t i = 0; i < n; ++i) cells[i] = cellOf(points_[i][0], points_[i][1], points_[i][2]);

  // Pass 1: the distinct cells and their point counts (in `end`), table kept under half full.
  table_.assign(16, Cell{});
  slot_mask_ = table_.size() - 1;
  size_t used = 0;
  const auto slotOf = [this](const std::array<int32_t, 3>& c) {
    uint64_t slot = hashCell(c[0], c[1], c[2]) & slot_mask_;
    while (table_[slot].x != kEmpty &&
           (table_[slot].x != c[0] || table_[slot].y != c[1] || table_[slot].z != c[2]))
      slot = (slot + 1) & slot_mask_;
    return slot;
  };
  for (const auto& c : cells) {
    uint64_t slot = slotOf(c);
    if (table_[slot].x != kEmpty) {
      ++table_[slot].end;
      continue;
    }
    if (2 * (used + 1) > table_.size()) {
      std::vector<Cell> old(2 * table_.size(), Cell{});
      old.swap(table_);
      slot_mask_ = table_.size() - 1;
      for (const Cell& e : old)
        if (e.x != kEmpty) table_[slotOf({e.x, e.y, e.z})] = e;
      slot = slotOf(c);
    }
    table_[slot] = {c[0], c[1], c[2], 0, 1};
    ++used;
  }
  // Pass 2: each cell's run, in slot order; `end` becomes the fill cursor.
  uint32_t offset = 0;
  for (Cell& e : table_) {
    if (e.x == kEmpty) continue;
    const uint32_t count = e.end - e.begin;
    e.begin = e.end = offset;
    offset += count;
  }
  // Pass 3: the points into their runs.
  std::vector<std::array<float, 3>> sorted(n);
  for (size_t i = 0; i < n; ++i) sorted[table_[slotOf(cells[i])].end++] = points_[i];
  points_ = std::move(sorted);
  built_ = true;
}

const RadiusSearch::Cell* RadiusSearch::find(int32_t x, int32_t y, int32_t z) const {
  for (uint64_t slot = hashCell(x, y, z) & slot_mask_;; slot = (slot + 1) & slot_mask_) {
    const Cell& c = table_[slot];
    if (c.x == kEmpty) return nullptr;
    if (c.x == x && c.y == y && c.z == z) return &c;
  }
}

bool RadiusSearch::anyWithin(const octomap::point3d& query) const {
  if (!built_) throw std::logic_error("RadiusSearch::anyWithin before build()");
  if (points_.empty()) return false;
  const double qx = query.x(), qy = query.y(), qz = query.z();
  const auto home = cellOf(qx, qy, qz);
  const double r2 = radius_ * radius_;
  const auto near = [&](const Cell* c) {
    if (!c) return false;
    for (uint32_t i = c->begin; i < c->end; ++i) {
      const double dx = points_[i][0] - qx, dy = points_[i][1] - qy, dz = points_[i][2] - qz;
      if (dx * dx + dy * dy + dz * dz <= r2) return true;
    }
    return false;
  };
  if (near(find(home[0], home[1], home[2]))) return true;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz)
        if ((dx || dy || dz) && near(find(home[0] + dx, home[1] + dy, home[2] + dz))) return true;
  return false;
}

std::vector<uint8_t> RadiusSearch::anyWithin(const octomap::Pointcloud& queries, unsigned threads) const {
  if (threads == 0) throw std::invalid_argument("RadiusSearch::anyWithin: threads must be >= 1");
  if (!built_) throw std::logic_error("RadiusSearch::anyWithin before build()");
  std::vector<uint8_t> out(queries.size(), 0);
  const auto range = [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) out[i] = anyWithin(queries[i]) ? 1 : 0;
  };
  if (threads == 1 || queries.size() < 8192) {
    range(0, queries.size());
    return out;
  }
  // No more than TBB runs: asking for more makes it warn on stderr.
  tbb::task_arena arena(std::max(1, std::min(static_cast<int>(threads), tbb::info::default_concurrency())));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, queries.size(), 4096),
                      [&](const tbb::blocked_range<size_t>& r) { range(r.begin(), r.end()); });
  });
  return out;
}

}  // namespace cndt::eval
