#pragma once
// The per-thread table of voxels a scan's rays traverse, in blocks of 4x4x4
// voxels. A ray steps through neighbouring voxels, so it stays about four
// steps in a block and needs one hash probe per block, not per voxel.
//
// The hash index holds only a block's number (16-byte slots); the blocks
// themselves live in a pool in the order the rays first reach them, so the
// blocks a ray walks through lie next to each other in memory instead of
// being scattered over the hash table (probing the scattered table was a
// cache miss on most block changes). Within a block, the voxels are in
// Morton order, so a 2x2x2 corner shares a cache line; a bit per voxel says
// which were visited in this scan, so a block needs no clearing and reading
// it back skips the unvisited voxels with a bit scan.
//
// Insert-only; emptied in O(1) per scan by a generation stamp in the index's
// top 16 bits; index and pool keep their capacity from scan to scan.

#include <cstdint>
#include <memory>
#include <vector>

#include "VoxelBlock.h"

namespace cndt::detail {

template <typename V>
class ScanBlockMap {
 public:
  static constexpr unsigned kVoxels = 64;  // 4x4x4
  struct alignas(64) Block {
    V entries[kVoxels];    // by voxelInBlock; valid where visited
    uint64_t visited = 0;  // bit v: entries[v] was visited in this scan
    uint64_t key = 0;      // the block key (blockKeyOf)
    uint64_t marked = 0;   // the caller's bits, set when the block is created
  };
  static constexpr uint64_t kKeyMask = (uint64_t{1} << 48) - 1;

  ScanBlockMap() = default;  // allocates on first use: a map that is only read needs none

  void newScan() {
    used_ = 0;
    if (++generation_ == (1u << 16)) {
      for (Slot& s : slots_) s.tagged = 0;
      generation_ = 1;
    }
  }

  /// The block of `block_key`, with no voxel visited on its first use in
  /// this scan (then `created` is set). The reference stays valid until the
  /// next newScan().
  Block& block(uint64_t block_key, bool& created) {
    if (slots_.empty()) allocate(1u << 12);
    if ((used_ + 1) * 2 > slots_.size()) grow();
    const uint64_t tagged = (static_cast<uint64_t>(generation_) << 48) | block_key;
    for (size_t i = indexOf(block_key);; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if ((s.tagged >> 48) != generation_) {
        s.tagged = tagged;
        s.block = static_cast<uint32_t>(used_);
        created = true;
        return newBlock(block_key);
      }
      if (s.tagged == tagged) {
        created = false;
        return at(s.block);
      }
    }
  }

  /// f(block) for every block used in this scan, in the order of first use.
  template <typename F>
  void forEachBlock(F&& f) const {
    for (size_t i = 0; i < used_; ++i) f(at(i));
  }

  size_t blocksUsed() const { return used_; }
  size_t memoryUsage() const {
    return slots_.capacity() * sizeof(Slot) + pool_.size() * kPoolChunk * sizeof(Block) +
           pool_.capacity() * sizeof(pool_[0]);
  }

 private:
  struct Slot {
    uint64_t tagged = 0;  // generation << 48 | block key
    uint32_t block = 0;   // its place in the pool
  };
  static constexpr size_t kPoolChunkBits = 8;  // blocks are allocated 256 at a time
  static constexpr size_t kPoolChunk = size_t{1} << kPoolChunkBits;

  Block& at(size_t i) const { return pool_[i >> kPoolChunkBits][i & (kPoolChunk - 1)]; }
  Block& newBlock(uint64_t block_key) {
    if (used_ == pool_.size() * kPoolChunk) pool_.push_back(std::make_unique<Block[]>(kPoolChunk));
    Block& b = at(used_++);
    b.visited = 0;
    b.key = block_key;
    return b;
  }
  size_t indexOf(uint64_t key) const {
    return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_) & mask_;
  }
  void allocate(size_t capacity) {
    slots_.assign(capacity, Slot{});
    mask_ = capacity - 1;
    shift_ = 64;
    for (size_t c = capacity; c > 1; c >>= 1) --shift_;
  }
  // Twice the slots; the blocks stay where they are in the pool.
  void grow() {
    std::vector<Slot> old;
    old.swap(slots_);
    const uint64_t gen = generation_;
    allocate(old.size() * 2);
    generation_ = 1;
    for (const Slot& o : old) {
      if ((o.tagged >> 48) != gen) continue;
      const uint64_t key = o.tagged & kKeyMask;
      size_t i = indexOf(key);
      while ((slots_[i].tagged >> 48) == generation_) i = (i + 1) & mask_;
      slots_[i] = {(static_cast<uint64_t>(generation_) << 48) | key, o.block};
    }
  }

  std::vector<Slot> slots_;
  std::vector<std::unique_ptr<Block[]>> pool_;
  size_t used_ = 0;  // blocks used in this scan: the first used_ of the pool
  uint32_t generation_ = 1;
  size_t mask_ = 0;
  unsigned shift_ = 52;
};

}  // namespace cndt::detail
