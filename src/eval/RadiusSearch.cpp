#include "cndt_octomap/eval/RadiusSearch.h"

#include <tbb/blocked_range.h>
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

void RadiusSearch::build() {
  if (built_) return;
  struct Keyed {
    std::array<int32_t, 3> cell;
    uint32_t index;
  };
  std::vector<Keyed> keyed(points_.size());
  for (size_t i = 0; i < points_.size(); ++i)
    keyed[i] = {cellOf(points_[i][0], points_[i][1], points_[i][2]), static_cast<uint32_t>(i)};
  std::sort(keyed.begin(), keyed.end(),
            [](const Keyed& a, const Keyed& b) { return a.cell != b.cell ? a.cell < b.cell : a.index < b.index; });
  std::vector<std::array<float, 3>> sorted(points_.size());
  size_t cells = 0;
  for (size_t i = 0; i < keyed.size(); ++i) {
    sorted[i] = points_[keyed[i].index];
    cells += i == 0 || keyed[i].cell != keyed[i - 1].cell;
  }
  points_ = std::move(sorted);

  size_t slots = 16;
  while (slots < 2 * cells) slots *= 2;  // load factor <= 0.5
  table_.assign(slots, Cell{});
  slot_mask_ = slots - 1;
  for (size_t begin = 0; begin < keyed.size();) {
    size_t end = begin + 1;
    while (end < keyed.size() && keyed[end].cell == keyed[begin].cell) ++end;
    const auto& c = keyed[begin].cell;
    uint64_t slot = hashCell(c[0], c[1], c[2]) & slot_mask_;
    while (table_[slot].begin != table_[slot].end) slot = (slot + 1) & slot_mask_;
    table_[slot] = {c[0], c[1], c[2], static_cast<uint32_t>(begin), static_cast<uint32_t>(end)};
    begin = end;
  }
  built_ = true;
}

const RadiusSearch::Cell* RadiusSearch::find(int32_t x, int32_t y, int32_t z) const {
  for (uint64_t slot = hashCell(x, y, z) & slot_mask_;; slot = (slot + 1) & slot_mask_) {
    const Cell& c = table_[slot];
    if (c.begin == c.end) return nullptr;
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
  tbb::task_arena arena(static_cast<int>(threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, queries.size(), 4096),
                      [&](const tbb::blocked_range<size_t>& r) { range(r.begin(), r.end()); });
  });
  return out;
}

}  // namespace cndt::eval
