#pragma once
// The scan-local NDT grid (NDT-OM step 1): the scan's points grouped by map
// voxel, with per voxel the point count, mean, scatter matrix and the
// histogram of the points' labels.

// OcTreeKey.h needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>
#include <octomap/Pointcloud.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace cndt {

/// (label, points) pairs of one cell. The first few live inline: most
/// cells see one or two labels, and a scan has tens of thousands of cells,
/// so a heap block per cell would cost more than the cell's sums.
class LabelPoints {
 public:
  using value_type = std::pair<uint32_t, uint32_t>;

  LabelPoints() = default;
  LabelPoints(const LabelPoints&) = default;
  LabelPoints& operator=(const LabelPoints&) = default;
  /// Moving leaves the source empty.
  LabelPoints(LabelPoints&& o) noexcept : inline_(o.inline_), heap_(std::move(o.heap_)), size_(o.size_) {
    o.heap_.clear();
    o.size_ = 0;
  }
  LabelPoints& operator=(LabelPoints&& o) noexcept {
    inline_ = o.inline_;
    heap_ = std::move(o.heap_);
    size_ = o.size_;
    o.heap_.clear();
    o.size_ = 0;
    return *this;
  }

  const value_type* begin() const { return heap_.empty() ? inline_.data() : heap_.data(); }
  const value_type* end() const { return begin() + size_; }
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const value_type& front() const { return *begin(); }
  const value_type& operator[](size_t i) const { return begin()[i]; }

  /// Adds `points` to `label`'s count (a new entry at the end if absent).
  void add(uint32_t label, uint32_t points) {
    value_type* b = mutableBegin();
    for (uint32_t i = 0; i < size_; ++i)
      if (b[i].first == label) {
        b[i].second += points;
        return;
      }
    if (heap_.empty() && size_ < kInline) {
      inline_[size_++] = {label, points};
      return;
    }
    if (heap_.empty()) heap_.assign(inline_.begin(), inline_.end());
    heap_.emplace_back(label, points);
    ++size_;
  }
  /// Heaviest first; ties by label.
  void sortHeaviestFirst();

 private:
  static constexpr uint32_t kInline = 3;
  value_type* mutableBegin() { return heap_.empty() ? inline_.data() : heap_.data(); }

  std::array<value_type, kInline> inline_{};
  std::vector<value_type> heap_;  // every entry, once there are more than kInline
  uint32_t size_ = 0;
};

struct LocalNdtCell {
  octomap::OcTreeKey key;
  uint32_t count = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  /// (label, points) pairs, heaviest first; ties by label.
  LabelPoints labels;
};

struct LocalGridLimits {
  double min_range_m = 0.0;   ///< points closer to the origin are dropped
  double max_range_m = -1.0;  ///< points farther are dropped; <= 0: no limit
};

struct LocalNdtGrid {
  std::vector<LocalNdtCell> cells;  ///< sorted by key in OctoMap's child order
  size_t points_used = 0;
  size_t points_skipped = 0;        ///< non-finite, out of range or outside the key space
};

/// Groups `points` (world frame) into voxels of `resolution` (OctoMap's key
/// grid, depth 16). `labels` may be null; otherwise it holds one label per
/// point. Deterministic: cells come out sorted by Morton code, and each
/// cell's sums are taken in point order.
LocalNdtGrid buildLocalNdtGrid(const octomap::Pointcloud& points, const uint32_t* labels,
                               const octomap::point3d& origin, double resolution,
                               const LocalGridLimits& limits);

/// Runs body(i) for i in [0, n), in any order, possibly concurrently.
using ParallelFor = std::function<void(size_t n, const std::function<void(size_t)>& body)>;
/// The same, the work spread by `parallel`; the result does not depend on it.
LocalNdtGrid buildLocalNdtGrid(const octomap::Pointcloud& points, const uint32_t* labels,
                               const octomap::point3d& origin, double resolution,
                               const LocalGridLimits& limits, const ParallelFor& parallel);

/// Buffers that a stream of scans reuses, so that building each scan's grid
/// allocates (and page-faults) nothing once they have grown. One per stream;
/// not to be shared by concurrent builds.
class LocalGridWorkspace {
 public:
  LocalGridWorkspace();
  ~LocalGridWorkspace();
  LocalGridWorkspace(LocalGridWorkspace&&) noexcept;
  LocalGridWorkspace& operator=(LocalGridWorkspace&&) noexcept;

 private:
  friend void buildLocalNdtGrid(const octomap::Pointcloud&, const uint32_t*, const octomap::point3d&,
                                double, const LocalGridLimits&, const ParallelFor&,
                                LocalGridWorkspace&, LocalNdtGrid&);
  struct Buffers;
  std::unique_ptr<Buffers> buffers_;
};

/// The same into `grid` (its storage reused), with `workspace`'s buffers.
void buildLocalNdtGrid(const octomap::Pointcloud& points, const uint32_t* labels,
                       const octomap::point3d& origin, double resolution,
                       const LocalGridLimits& limits, const ParallelFor& parallel,
                       LocalGridWorkspace& workspace, LocalNdtGrid& grid);

/// 48-bit Morton code whose 3-bit groups, from the most significant, are the
/// child indices OctoMap uses from the root down: sorting by it gives
/// depth-first order of the tree.
inline uint64_t mortonCode(const octomap::OcTreeKey& k) {
  auto spread = [](uint64_t v) {  // 16 bits -> every third bit of 48
    v &= 0xFFFF;
    v = (v | (v << 16)) & 0x0000FF0000FFull;
    v = (v | (v << 8)) & 0x00F00F00F00Full;
    v = (v | (v << 4)) & 0x0C30C30C30C3ull;
    v = (v | (v << 2)) & 0x249249249249ull;
    return v;
  };
  return spread(k[0]) | (spread(k[1]) << 1) | (spread(k[2]) << 2);
}

}  // namespace cndt
