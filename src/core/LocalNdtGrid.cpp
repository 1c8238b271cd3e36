#include "cndt_octomap/LocalNdtGrid.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "FlatKeyMap.h"

namespace cndt {
namespace {

constexpr int kCenter = 32768;

struct Accumulator {
  octomap::OcTreeKey key;
  uint32_t count = 0;
  // Sums of d = p - voxel centre: small numbers, so one pass stays exact
  // enough even far from the map origin.
  double sx = 0, sy = 0, sz = 0;
  double sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
  std::vector<std::pair<uint32_t, uint32_t>> labels;
};

bool toKey(double c, double inv_res, octomap::key_type& k) {
  const double scaled = std::floor(c * inv_res);
  if (!(scaled >= -kCenter && scaled < kCenter)) return false;  // also rejects NaN
  k = static_cast<octomap::key_type>(static_cast<int>(scaled) + kCenter);
  return true;
}

}  // namespace

namespace {

constexpr size_t kChunkPoints = 16384;

// One chunk's voxels, accumulated in point order.
struct ChunkGrid {
  detail::FlatKeyMap<uint32_t> index{2048};
  std::vector<Accumulator> acc;
  size_t used = 0, skipped = 0;
};

void accumulateChunk(const octomap::Pointcloud& points, const uint32_t* labels, size_t begin,
                     size_t end, const octomap::point3d& origin, double resolution,
                     const LocalGridLimits& limits, ChunkGrid& out) {
  const double inv_res = 1.0 / resolution;
  const double min_r2 = limits.min_range_m * limits.min_range_m;
  const bool limit_max = limits.max_range_m > 0.0;
  const double max_r2 = limits.max_range_m * limits.max_range_m;
  const double ox = origin.x(), oy = origin.y(), oz = origin.z();
  for (size_t i = begin; i < end; ++i) {
    const octomap::point3d& p = points[i];
    const double x = p.x(), y = p.y(), z = p.z();
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      ++out.skipped;
      continue;
    }
    const double r2 = (x - ox) * (x - ox) + (y - oy) * (y - oy) + (z - oz) * (z - oz);
    if (r2 < min_r2 || (limit_max && r2 > max_r2)) {
      ++out.skipped;
      continue;
    }
    octomap::OcTreeKey key;
    if (!toKey(x, inv_res, key[0]) || !toKey(y, inv_res, key[1]) || !toKey(z, inv_res, key[2])) {
      ++out.skipped;
      continue;
    }
    uint32_t& slot = out.index[detail::packKey(key)];
    if (slot == 0) {
      out.acc.emplace_back();
      out.acc.back().key = key;
      slot = static_cast<uint32_t>(out.acc.size());  // 1-based: 0 means new
    }
    Accumulator& a = out.acc[slot - 1];
    const double dx = x - (key[0] - kCenter + 0.5) * resolution;
    const double dy = y - (key[1] - kCenter + 0.5) * resolution;
    const double dz = z - (key[2] - kCenter + 0.5) * resolution;
    ++a.count;
    a.sx += dx;
    a.sy += dy;
    a.sz += dz;
    a.sxx += dx * dx;
    a.sxy += dx * dy;
    a.sxz += dx * dz;
    a.syy += dy * dy;
    a.syz += dy * dz;
    a.szz += dz * dz;
    if (labels) {
      const uint32_t l = labels[i];
      auto it = std::find_if(a.labels.begin(), a.labels.end(),
                             [l](const auto& e) { return e.first == l; });
      if (it == a.labels.end())
        a.labels.emplace_back(l, 1u);
      else
        ++it->second;
    }
    ++out.used;
  }
}

void mergeInto(Accumulator& into, const Accumulator& from) {
  into.count += from.count;
  into.sx += from.sx;
  into.sy += from.sy;
  into.sz += from.sz;
  into.sxx += from.sxx;
  into.sxy += from.sxy;
  into.sxz += from.sxz;
  into.syy += from.syy;
  into.syz += from.syz;
  into.szz += from.szz;
  for (const auto& [label, n] : from.labels) {
    auto it = std::find_if(into.labels.begin(), into.labels.end(),
                           [l = label](const auto& e) { return e.first == l; });
    if (it == into.labels.end())
      into.labels.emplace_back(label, n);
    else
      it->second += n;
  }
}

}  // namespace

LocalNdtGrid buildLocalNdtGrid(const octomap::Pointcloud& points, const uint32_t* labels,
                               const octomap::point3d& origin, double resolution,
                               const LocalGridLimits& limits) {
  return buildLocalNdtGrid(points, labels, origin, resolution, limits,
                           [](size_t n, const std::function<void(size_t)>& body) {
                             for (size_t i = 0; i < n; ++i) body(i);
                           });
}

LocalNdtGrid buildLocalNdtGrid(const octomap::Pointcloud& points, const uint32_t* labels,
                               const octomap::point3d& origin, double resolution,
                               const LocalGridLimits& limits, const ParallelFor& parallel) {
  // Fixed chunks of points, accumulated independently and merged in chunk
  // order: the sums are the same whatever runs the chunks, and on how many
  // threads.
  const size_t chunks = (points.size() + kChunkPoints - 1) / kChunkPoints;
  std::vector<ChunkGrid> parts(chunks);
  parallel(chunks, [&](size_t c) {
    accumulateChunk(points, labels, c * kChunkPoints, std::min(points.size(), (c + 1) * kChunkPoints),
                    origin, resolution, limits, parts[c]);
  });
  LocalNdtGrid grid;
  std::vector<Accumulator> acc;
  if (chunks == 1) {
    acc = std::move(parts[0].acc);
  } else {
    size_t total = 0;
    for (const ChunkGrid& p : parts) total += p.acc.size();
    detail::FlatKeyMap<uint32_t> index(total + 16);
    acc.reserve(total);
    for (ChunkGrid& p : parts) {
      for (Accumulator& a : p.acc) {
        uint32_t& slot = index[detail::packKey(a.key)];
        if (slot == 0) {
          acc.push_back(std::move(a));
          slot = static_cast<uint32_t>(acc.size());
        } else {
          mergeInto(acc[slot - 1], a);
        }
      }
    }
  }
  for (const ChunkGrid& p : parts) {
    grid.points_used += p.used;
    grid.points_skipped += p.skipped;
  }

  // Cells in Morton order (the order every later step walks): sort the
  // codes with their indices, then build each cell in its final slot, so no
  // cell (mean, scatter, labels) is ever moved. Keys are unique, so the
  // order is fully determined.
  const size_t blocks = (acc.size() + 1023) / 1024;
  std::vector<std::pair<uint64_t, uint32_t>> order(acc.size());
  parallel(blocks, [&](size_t block) {
    for (size_t c = block * 1024; c < std::min(acc.size(), (block + 1) * 1024); ++c)
      order[c] = {mortonCode(acc[c].key), static_cast<uint32_t>(c)};
  });
  std::sort(order.begin(), order.end());
  grid.cells.resize(acc.size());
  parallel(blocks, [&](size_t block) {
    for (size_t rank = block * 1024; rank < std::min(acc.size(), (block + 1) * 1024); ++rank) {
      Accumulator& a = acc[order[rank].second];
      LocalNdtCell& cell = grid.cells[rank];
      cell.key = a.key;
      cell.count = a.count;
      const double n = a.count;
      const Eigen::Vector3d s(a.sx, a.sy, a.sz);
      const Eigen::Vector3d center((a.key[0] - kCenter + 0.5) * resolution,
                                   (a.key[1] - kCenter + 0.5) * resolution,
                                   (a.key[2] - kCenter + 0.5) * resolution);
      cell.mean = center + s / n;
      Eigen::Matrix3d sq;
      sq << a.sxx, a.sxy, a.sxz, a.sxy, a.syy, a.syz, a.sxz, a.syz, a.szz;
      cell.scatter = sq - s * s.transpose() / n;
      std::sort(a.labels.begin(), a.labels.end(), [](const auto& l, const auto& r) {
        return l.second != r.second ? l.second > r.second : l.first < r.first;
      });
      cell.labels = std::move(a.labels);
    }
  });
  return grid;
}

}  // namespace cndt
