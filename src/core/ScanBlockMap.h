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

#include <octomap/OcTreeKey.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace cndt::detail {

template <typename V>
class ScanBlockMap {
 public:
  static constexpr unsigned kVoxels = 64;  // 4x4x4
  struct alignas(64) Block {
    V entries[kVoxels];    // by the voxel's Morton code within the block; valid where visited
    uint64_t visited = 0;  // bit v: entries[v] was visited in this scan
    uint64_t key = 0;      // the block key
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

  /// The key of the block holding voxel k: every coordinate divided by 4.
  static uint64_t blockKey(const octomap::OcTreeKey& k) {
    return static_cast<uint64_t>(k[0] >> 2) | (static_cast<uint64_t>(k[1] >> 2) << 16) |
           (static_cast<uint64_t>(k[2] >> 2) << 32);
  }
  /// Voxel k's place in its block: the low six bits of its Morton code
  /// (x in bit 0, y in bit 1, z in bit 2, then the same one level up).
  static unsigned voxelOf(const octomap::OcTreeKey& k) {
    const unsigned x = k[0] & 3u, y = k[1] & 3u, z = k[2] & 3u;
    return (x & 1u) | ((y & 1u) << 1) | ((z & 1u) << 2) | ((x & 2u) << 2) | ((y & 2u) << 3) | ((z & 2u) << 4);
  }
  /// The key of voxel v of the block with key block_key.
  static octomap::OcTreeKey keyOf(uint64_t block_key, unsigned v) {
    auto axis = [&](unsigned a) {
      const unsigned base = static_cast<unsigned>((block_key >> (16 * a)) & 0xFFFF);
      return static_cast<octomap::key_type>(4 * base + ((v >> a) & 1u) + (((v >> (a + 3)) & 1u) << 1));
    };
    return octomap::OcTreeKey(axis(0), axis(1), axis(2));
  }

  /// The block of `block_key`, with no voxel visited on its first use in
  /// this scan. The reference stays valid until the next newScan().
  Block& block(uint64_t block_key) {
    if (slots_.empty()) allocate(1u << 12);
    if ((used_ + 1) * 2 > slots_.size()) grow();
    const uint64_t tagged = (static_cast<uint64_t>(generation_) << 48) | block_key;
    for (size_t i = indexOf(block_key);; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if ((s.tagged >> 48) != generation_) {
        s.tagged = tagged;
        s.block = static_cast<uint32_t>(used_);
        return newBlock(block_key);
      }
      if (s.tagged == tagged) return at(s.block);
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
