#pragma once
// A map from packed voxel key to a small value, with, per 4x4x4 block of
// voxels (VoxelBlock.h), a 64-bit mask of the voxels it holds. The ray step
// crosses about a million voxels a scan at 0.2 m and almost none is in such
// a map (the cell index of payload cells, the scan's own Gaussians), so one
// probe per block answers for all its voxels.

#include <cstddef>
#include <cstdint>

#include "FlatKeyMap.h"
#include "VoxelBlock.h"

namespace cndt::detail {

template <typename V>
class BlockMaskedMap {
 public:
  explicit BlockMaskedMap(size_t expected = 16) : values_(expected), blocks_(expected / 4 + 16) {}

  const V* find(uint64_t packed) const { return values_.find(packed); }
  size_t size() const { return values_.size(); }

  void insert(uint64_t packed, V value) {
    values_[packed] = value;
    blocks_[blockKeyOfPacked(packed)] |= uint64_t{1} << voxelInBlock(unpackKey(packed));
  }
  void erase(uint64_t packed) {
    if (!values_.erase(packed)) return;
    const uint64_t block = blockKeyOfPacked(packed);
    uint64_t* mask = blocks_.find(block);
    *mask &= ~(uint64_t{1} << voxelInBlock(unpackKey(packed)));
    if (*mask == 0) blocks_.erase(block);
  }
  /// Empties the map, keeping at most `keep_capacity` slots allocated.
  void clear(size_t keep_capacity = 0) {
    values_.clear(keep_capacity);
    blocks_.clear(keep_capacity);
  }

  /// Bit v set: voxel v of the block (voxelInBlock) is in the map.
  uint64_t blockMask(uint64_t block_key) const {
    const uint64_t* mask = blocks_.find(block_key);
    return mask ? *mask : 0;
  }

  template <typename F>
  void forEach(F&& f) const {
    values_.forEach(f);
  }
  size_t memoryUsage() const { return values_.memoryUsage() + blocks_.memoryUsage(); }

 private:
  FlatKeyMap<V> values_;
  FlatKeyMap<uint64_t> blocks_;  // block key -> mask, only blocks with a voxel in the map
};

}  // namespace cndt::detail
