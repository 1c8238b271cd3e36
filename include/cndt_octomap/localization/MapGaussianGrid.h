#pragma once
// The map side of NDT-MCL: the Gaussians of a ClusteredNdtOcTree cached in a
// hash grid at the map's resolution, built once, so that the hot loop of the
// filter (one lookup per scan cell per particle) costs a hash probe instead
// of an octree descent. Read-only after construction: safe to query from
// any number of threads.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>
// after <cstddef> and <cstdint>: OcTreeKey.h uses size_t and uint16_t without including them
#include <octomap/OcTreeKey.h>

#include "cndt_octomap/localization/Gaussian.h"

namespace cndt {
class ClusteredNdtOcTree;
}

namespace cndt::localization {

class MapGaussianGrid {
 public:
  /// A cell as the filter's hot loop reads it: in the hash slot itself (one
  /// memory access per lookup), in single precision (ample for metres and
  /// square metres at map scale; the arithmetic is done in double).
  struct CompactGaussian {
    float mean[3];        ///< m
    float covariance[6];  ///< regularised, upper triangle xx xy xz yy yz zz (m^2)
  };

  /// Every occupied leaf of `map` with a valid Gaussian (hasGaussian()),
  /// its covariance regularised with the map's eigenvalue ratio. Cells
  /// whose covariance is degenerate are left out. The map is only read.
  explicit MapGaussianGrid(const ClusteredNdtOcTree& map);

  /// A grid of given cells (for tests): each Gaussian is stored in the
  /// voxel that contains its mean; a later one replaces an earlier one in
  /// the same voxel. Covariances are taken as they are.
  MapGaussianGrid(double resolution_m, const std::vector<Gaussian>& cells, double eigenvalue_ratio = 1000.0);

  double resolution() const { return resolution_; }
  /// The ratio the covariances were regularised with (for the scan cells).
  double eigenvalueRatio() const { return eigenvalue_ratio_; }
  size_t size() const { return cells_.size(); }
  /// Bytes held by the grid.
  size_t memoryUsage() const;

  /// The Gaussian of the map cell that contains `p_world`, or nullptr when
  /// that cell has none (or p lies outside the map's key space).
  const Gaussian* find(const Eigen::Vector3d& p_world) const {
    uint64_t key;
    if (!packedKey(p_world, key)) return nullptr;
    return findKey(key);
  }
  /// The same as find(), in the compact form.
  const CompactGaussian* findCompact(const Eigen::Vector3d& p_world) const {
    uint64_t key;
    if (!packedKey(p_world, key)) return nullptr;
    const Slot* s = findSlot(key);
    return s ? &s->compact : nullptr;
  }
  /// All cells, in the order of their packed keys (z major, x minor).
  const std::vector<Gaussian>& cells() const { return cells_; }

 private:
  struct Slot {
    uint64_t key;
    uint32_t cell;  // index into cells_
    CompactGaussian compact;
  };
  static constexpr uint64_t kEmpty = ~uint64_t{0};
  static constexpr int kKeyMax = 32768;  // octomap::OcTreeKey's centre (depth 16)

  // OctoMap's own coordToKeyChecked: floor(x / resolution) + 32768 in [0, 65536).
  bool packedKey(const Eigen::Vector3d& p, uint64_t& key) const {
    uint64_t k = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const double scaled = p[axis] * inverse_resolution_;
      if (!(scaled >= -kKeyMax && scaled < kKeyMax)) return false;  // also NaN
      // floor without a libm call (x86-64's baseline has no rounding instruction)
      int voxel = static_cast<int>(scaled);
      voxel -= scaled < voxel;
      k |= static_cast<uint64_t>(voxel + kKeyMax) << (16 * axis);
    }
    key = k;
    return true;
  }
  static uint64_t pack(const octomap::OcTreeKey& key) {
    return uint64_t{key[0]} | uint64_t{key[1]} << 16 | uint64_t{key[2]} << 32;
  }
  size_t slotOf(uint64_t key) const { return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_); }
  const Slot* findSlot(uint64_t key) const {
    for (size_t i = slotOf(key);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.key == key) return &s;
      if (s.key == kEmpty) return nullptr;
    }
  }
  const Gaussian* findKey(uint64_t key) const {
    const Slot* s = findSlot(key);
    return s ? &cells_[s->cell] : nullptr;
  }
  void buildTable(std::vector<std::pair<uint64_t, Gaussian>>& keyed);

  double resolution_ = 0.0;
  double inverse_resolution_ = 0.0;
  double eigenvalue_ratio_ = 1000.0;
  std::vector<Gaussian> cells_;
  std::vector<Slot> slots_;
  size_t mask_ = 0;
  int shift_ = 64;
};

}  // namespace cndt::localization
