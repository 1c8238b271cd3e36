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

  void reset() {
    index.clear();
    acc.clear();
    used = skipped = 0;
  }
};

// One Morton range's voxels: each the first piece of it, the later pieces
// merged into that one.
struct Bucket {
  detail::FlatKeyMap<uint32_t> index;
  std::vector<std::pair<uint64_t, Accumulator*>> voxels;
};

void accumulateChunk(const octomap::Pointcloud& points, const uint32_t* labels, size_t begin,
                     size_t end, const octomap::point3d& origin, double resolution,
                     const LocalGridLimits& limits, ChunkGrid& out) {
  const double inv_res = 1.0 / resolution;
  const double min_r2 = limits.min_range_m * limits.min_range_m;
  const bool limit_max = limits.max_range_m > 0.0;
  const double max_r2 = limits.max_range_m * limits.max_range_m;
  const double ox = origin.x(), oy = origin.y(), oz = origin.z();
  uint64_t last_packed = detail::FlatKeyMap<uint32_t>::kEmpty;
  uint32_t last_slot = 0;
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
    // A LiDAR's consecutive points are neighbours along a scan line, mostly
    // in the same voxel: the last voxel's slot is kept, skipping the probe.
    const uint64_t packed = detail::packKey(key);
    if (packed != last_packed) {
      uint32_t& slot = out.index[packed];
      if (slot == 0) {
        out.acc.emplace_back();
        out.acc.back().key = key;
        slot = static_cast<uint32_t>(out.acc.size());  // 1-based: 0 means new
      }
      last_packed = packed;
      last_slot = slot;
    }
    Accumulator& a = out.acc[last_slot - 1];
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

struct LocalGridWorkspace::Buffers {
  std::vector<ChunkGrid> chunks;
  std::vector<Bucket> buckets;
  std::vector<uint64_t> sample;
  std::vector<size_t> offset;
};

LocalGridWorkspace::LocalGridWorkspace() : buffers_(std::make_unique<Buffers>()) {}
LocalGridWorkspace::~LocalGridWorkspace() = default;
LocalGridWorkspace::LocalGridWorkspace(LocalGridWorkspace&&) noexcept = default;
LocalGridWorkspace& LocalGridWorkspace::operator=(LocalGridWorkspace&&) noexcept = default;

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
  LocalGridWorkspace workspace;
  LocalNdtGrid grid;
  buildLocalNdtGrid(points, labels, origin, resolution, limits, parallel, workspace, grid);
  return grid;
}

namespace {

using Voxels = std::vector<std::pair<uint64_t, Accumulator*>>;

// Bucket bounds: quantiles of a sample of the chunks' Morton codes (bucket
// b holds the codes in [bound[b-1], bound[b])).
std::vector<uint64_t> bucketBounds(const std::vector<ChunkGrid>& parts, size_t chunks,
                                   std::vector<uint64_t>& sample) {
  sample.clear();
  for (size_t c = 0; c < chunks; ++c)
    for (size_t i = 0; i < parts[c].morton.size(); i += kSampleStride) sample.push_back(parts[c].morton[i]);
  std::sort(sample.begin(), sample.end());
  const size_t buckets = std::max<size_t>(1, std::min(kMaxBuckets, sample.size() / 8));
  std::vector<uint64_t> bound(buckets - 1);
  for (size_t b = 1; b < buckets; ++b) bound[b - 1] = sample[b * sample.size() / buckets];
  return bound;
}

// A chunk's accumulators by bucket, in chunk order (a counting sort).
void sortChunkByBucket(ChunkGrid& part, const std::vector<uint64_t>& bound) {
  const size_t buckets = bound.size() + 1;
  std::vector<uint32_t> bucket_of(part.acc.size());
  part.bucket_start.assign(buckets + 1, 0);
  for (size_t i = 0; i < part.acc.size(); ++i) {
    bucket_of[i] =
        static_cast<uint32_t>(std::upper_bound(bound.begin(), bound.end(), part.morton[i]) - bound.begin());
    ++part.bucket_start[bucket_of[i] + 1];
  }
  for (size_t b = 0; b < buckets; ++b) part.bucket_start[b + 1] += part.bucket_start[b];
  std::vector<uint32_t> next(part.bucket_start.begin(), part.bucket_start.end() - 1);
  part.by_bucket.resize(part.acc.size());
  for (size_t i = 0; i < part.acc.size(); ++i) part.by_bucket[next[bucket_of[i]]++] = static_cast<uint32_t>(i);
}

// One bucket: the pieces of each voxel merged into its first one, the
// voxels ordered by code (keys are unique, so the order is determined).
void mergeBucket(std::vector<ChunkGrid>& parts, size_t chunks, size_t b, Bucket& bucket) {
  size_t pieces = 0;
  for (size_t c = 0; c < chunks; ++c) pieces += parts[c].bucket_start[b + 1] - parts[c].bucket_start[b];
  Voxels& out = bucket.voxels;
  out.clear();
  out.reserve(pieces);
  bucket.index.clear();
  if (chunks > 1) bucket.index.reserve(pieces);
  for (size_t c = 0; c < chunks; ++c) {
    ChunkGrid& p = parts[c];
    for (uint32_t k = p.bucket_start[b]; k < p.bucket_start[b + 1]; ++k) {
      const uint32_t i = p.by_bucket[k];
      Accumulator& a = p.acc[i];
      if (chunks == 1) {  // one chunk: every voxel is whole already
        out.emplace_back(p.morton[i], &a);
        continue;
      }
      uint32_t& slot = bucket.index[detail::packKey(a.key)];
      if (slot == 0) {
        out.emplace_back(p.morton[i], &a);
        slot = static_cast<uint32_t>(out.size());
      } else {
        mergeInto(*out[slot - 1].second, a);
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
}

// A voxel's sums become its cell: mean, scatter about the mean, labels.
void writeCell(Accumulator& a, double resolution, LocalNdtCell& cell) {
  cell.key = a.key;
  cell.count = a.count;
  const double n = a.count;
  const Eigen::Vector3d s(a.sx, a.sy, a.sz);
  const Eigen::Vector3d center((a.key[0] - kCenter + 0.5) * resolution, (a.key[1] - kCenter + 0.5) * resolution,
                               (a.key[2] - kCenter + 0.5) * resolution);
  cell.mean = center + s / n;
  Eigen::Matrix3d sq;
  sq << a.sxx, a.sxy, a.sxz, a.sxy, a.syy, a.syz, a.sxz, a.syz, a.szz;
  cell.scatter = sq - s * s.transpose() / n;
  cell.labels = std::move(a.labels);
  cell.labels.sortHeaviestFirst();
}

}  // namespace

void buildLocalNdtGrid(const octomap::Pointcloud& points, const uint32_t* labels,
                       const octomap::point3d& origin, double resolution,
                       const LocalGridLimits& limits, const ParallelFor& parallel,
                       LocalGridWorkspace& workspace, LocalNdtGrid& grid) {
  LocalGridWorkspace::Buffers& w = *workspace.buffers_;
  // Fixed chunks of points, accumulated independently; a voxel seen by
  // several chunks is merged in chunk order. The sums are the same whatever
  // runs the chunks, and on how many threads.
  const size_t chunks = (points.size() + kChunkPoints - 1) / kChunkPoints;
  if (w.chunks.size() < chunks) w.chunks.resize(chunks);
  std::vector<ChunkGrid>& parts = w.chunks;
  parallel(chunks, [&](size_t c) {
    ChunkGrid& part = parts[c];
    part.reset();
    accumulateChunk(points, labels, c * kChunkPoints, std::min(points.size(), (c + 1) * kChunkPoints),
                    origin, resolution, limits, part);
    part.morton.resize(part.acc.size());
    for (size_t i = 0; i < part.acc.size(); ++i) part.morton[i] = mortonCode(part.acc[i].key);
  });
  grid.points_used = grid.points_skipped = 0;
  for (size_t c = 0; c < chunks; ++c) {
    grid.points_used += parts[c].used;
    grid.points_skipped += parts[c].skipped;
  }

  // The merge runs in Morton ranges (buckets), each on its own: a voxel has
  // one Morton code, so all its pieces meet in one bucket, and the buckets
  // laid end to end are the cells in Morton order (the order every later
  // step walks).
  const std::vector<uint64_t> bound = bucketBounds(parts, chunks, w.sample);
  const size_t buckets = bound.size() + 1;
  parallel(chunks, [&](size_t c) { sortChunkByBucket(parts[c], bound); });
  if (w.buckets.size() < buckets) w.buckets.resize(buckets);
  parallel(buckets, [&](size_t b) { mergeBucket(parts, chunks, b, w.buckets[b]); });
  std::vector<size_t>& offset = w.offset;
  offset.assign(buckets + 1, 0);
  for (size_t b = 0; b < buckets; ++b) offset[b + 1] = offset[b] + w.buckets[b].voxels.size();

  // Every cell is overwritten below, so only new slots are initialised.
  grid.cells.resize(offset.back());
  parallel(buckets, [&](size_t b) {
    const Voxels& voxels = w.buckets[b].voxels;
    for (size_t k = 0; k < voxels.size(); ++k) writeCell(*voxels[k].second, resolution, grid.cells[offset[b] + k]);
  });
}

void LabelPoints::sortHeaviestFirst() {
  value_type* b = mutableBegin();
  std::sort(b, b + size_, [](const value_type& l, const value_type& r) {
    return l.second != r.second ? l.second > r.second : l.first < r.first;
  });
}

}  // namespace cndt
