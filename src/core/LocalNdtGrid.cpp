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
  LabelPoints labels;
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
constexpr size_t kSampleStride = 16;  // every 16th code of each chunk bounds the buckets
constexpr size_t kMaxBuckets = 64;    // enough to keep many threads busy

// One chunk's voxels, accumulated in point order.
struct ChunkGrid {
  detail::FlatKeyMap<uint32_t> index{2048};
  std::vector<Accumulator> acc;
  std::vector<uint64_t> morton;         // of each accumulator
  std::vector<uint32_t> bucket_start;   // by_bucket ranges, one per bucket
  std::vector<uint32_t> by_bucket;      // accumulator indices grouped by bucket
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
    if (labels) a.labels.add(labels[i], 1u);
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
  for (const auto& [label, n] : from.labels) into.labels.add(label, n);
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
  // Fixed chunks of points, accumulated independently; a voxel seen by
  // several chunks is merged in chunk order. The sums are the same whatever
  // runs the chunks, and on how many threads.
  const size_t chunks = (points.size() + kChunkPoints - 1) / kChunkPoints;
  std::vector<ChunkGrid> parts(chunks);
  parallel(chunks, [&](size_t c) {
    accumulateChunk(points, labels, c * kChunkPoints, std::min(points.size(), (c + 1) * kChunkPoints),
                    origin, resolution, limits, parts[c]);
    ChunkGrid& part = parts[c];
    part.morton.resize(part.acc.size());
    for (size_t i = 0; i < part.acc.size(); ++i) part.morton[i] = mortonCode(part.acc[i].key);
  });
  LocalNdtGrid grid;
  for (const ChunkGrid& p : parts) {
    grid.points_used += p.used;
    grid.points_skipped += p.skipped;
  }

  // The merge runs in Morton ranges (buckets), each on its own: a voxel has
  // one Morton code, so all its pieces meet in one bucket, and the buckets
  // laid end to end are the cells in Morton order (the order every later
  // step walks). Bucket bounds are quantiles of a sample of the codes.
  std::vector<uint64_t> sample;
  for (const ChunkGrid& p : parts)
    for (size_t i = 0; i < p.morton.size(); i += kSampleStride) sample.push_back(p.morton[i]);
  std::sort(sample.begin(), sample.end());
  const size_t buckets = std::max<size_t>(1, std::min(kMaxBuckets, sample.size() / 8));
  std::vector<uint64_t> bound(buckets - 1);  // bucket b: codes in [bound[b-1], bound[b])
  for (size_t b = 1; b < buckets; ++b) bound[b - 1] = sample[b * sample.size() / buckets];
  auto bucketOf = [&](uint64_t m) {
    return static_cast<size_t>(std::upper_bound(bound.begin(), bound.end(), m) - bound.begin());
  };
  // Each chunk's accumulators by bucket, in chunk order (a counting sort).
  parallel(chunks, [&](size_t c) {
    ChunkGrid& part = parts[c];
    part.bucket_start.assign(buckets + 1, 0);
    std::vector<uint32_t> bucket(part.acc.size());
    for (size_t i = 0; i < part.acc.size(); ++i) {
      bucket[i] = static_cast<uint32_t>(bucketOf(part.morton[i]));
      ++part.bucket_start[bucket[i] + 1];
    }
    for (size_t b = 0; b < buckets; ++b) part.bucket_start[b + 1] += part.bucket_start[b];
    std::vector<uint32_t> next(part.bucket_start.begin(), part.bucket_start.end() - 1);
    part.by_bucket.resize(part.acc.size());
    for (size_t i = 0; i < part.acc.size(); ++i) part.by_bucket[next[bucket[i]]++] = static_cast<uint32_t>(i);
  });
  // Per bucket: merge the pieces of each voxel into its first one, then
  // order the voxels by code (keys are unique, so the order is determined).
  std::vector<std::vector<std::pair<uint64_t, Accumulator*>>> merged(buckets);
  parallel(buckets, [&](size_t b) {
    size_t pieces = 0;
    for (const ChunkGrid& p : parts) pieces += p.bucket_start[b + 1] - p.bucket_start[b];
    std::vector<std::pair<uint64_t, Accumulator*>>& out = merged[b];
    out.reserve(pieces);
    detail::FlatKeyMap<uint32_t> index(chunks > 1 ? pieces + 16 : 16);
    for (ChunkGrid& p : parts) {
      for (uint32_t k = p.bucket_start[b]; k < p.bucket_start[b + 1]; ++k) {
        const uint32_t i = p.by_bucket[k];
        Accumulator& a = p.acc[i];
        if (chunks == 1) {  // one chunk: every voxel is whole already
          out.emplace_back(p.morton[i], &a);
          continue;
        }
        uint32_t& slot = index[detail::packKey(a.key)];
        if (slot == 0) {
          out.emplace_back(p.morton[i], &a);
          slot = static_cast<uint32_t>(out.size());
        } else {
          mergeInto(*out[slot - 1].second, a);
        }
      }
    }
    std::sort(out.begin(), out.end(),
              [](const auto& l, const auto& r) { return l.first < r.first; });
  });
  std::vector<size_t> offset(buckets + 1, 0);
  for (size_t b = 0; b < buckets; ++b) offset[b + 1] = offset[b] + merged[b].size();

  grid.cells.resize(offset.back());
  parallel(buckets, [&](size_t b) {
    for (size_t k = 0; k < merged[b].size(); ++k) {
      Accumulator& a = *merged[b][k].second;
      LocalNdtCell& cell = grid.cells[offset[b] + k];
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
      cell.labels = std::move(a.labels);
      cell.labels.sortHeaviestFirst();
    }
  });
  return grid;
}

void LabelPoints::sortHeaviestFirst() {
  value_type* b = mutableBegin();
  std::sort(b, b + size_, [](const value_type& l, const value_type& r) {
    return l.second != r.second ? l.second > r.second : l.first < r.first;
  });
}

}  // namespace cndt
