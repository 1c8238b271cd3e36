#pragma once
// The per-thread table of voxels a scan's rays traverse, keyed by 2x2x2
// blocks of voxels: a ray steps through neighbouring voxels, so most steps
// stay in the block of the previous one and need no hash probe at all, and a
// block's eight entries share one slot. Insert-only; emptied in O(1) per
// scan by a generation stamp kept in the block key's top 16 bits; capacity
// is kept from scan to scan. The slots used in a scan are listed, so reading
// the table back costs the blocks used, not its capacity.

#include <octomap/OcTreeKey.h>

#include <cstdint>
#include <vector>

namespace cndt::detail {

template <typename V>
class ScanBlockMap {
 public:
  struct Block {
    uint64_t tagged = 0;  // generation << 48 | block key
    V entries[8];         // child (x & 1) | (y & 1) << 1 | (z & 1) << 2
  };
  static constexpr uint64_t kKeyMask = (uint64_t{1} << 48) - 1;

  ScanBlockMap() = default;  // allocates on first use: a map that is only read needs none

  void newScan() {
    used_.clear();
    if (++generation_ == (1u << 16)) {
      for (Block& b : slots_) b.tagged = 0;
      generation_ = 1;
    }
  }

  static uint64_t blockKey(const octomap::OcTreeKey& k) {
    return static_cast<uint64_t>(k[0] >> 1) | (static_cast<uint64_t>(k[1] >> 1) << 16) |
           (static_cast<uint64_t>(k[2] >> 1) << 32);
  }
  static unsigned childOf(const octomap::OcTreeKey& k) {
    return (k[0] & 1u) | ((k[1] & 1u) << 1) | ((k[2] & 1u) << 2);
  }

  /// The block of `block_key`, value-initialised on first use in this scan.
  Block& block(uint64_t block_key) {
    if (slots_.empty()) allocate(1u << 12);
    if ((used_.size() + 1) * 4 > slots_.size() * 3) grow();
    const uint64_t tagged = (static_cast<uint64_t>(generation_) << 48) | block_key;
    size_t i = indexOf(block_key);
    for (;;) {
      Block& b = slots_[i];
      if ((b.tagged >> 48) != generation_) {
        b.tagged = tagged;
        for (V& v : b.entries) v = V{};
        used_.push_back(static_cast<uint32_t>(i));
        return b;
      }
      if (b.tagged == tagged) return b;
      i = (i + 1) & mask_;
    }
  }

  /// f(block key, block) for every block used in this scan, in the order
  /// of first use.
  template <typename F>
  void forEachBlock(F&& f) const {
    for (const uint32_t i : used_) f(slots_[i].tagged & kKeyMask, slots_[i]);
  }

  size_t blocksUsed() const { return used_.size(); }
  size_t memoryUsage() const {
    return slots_.capacity() * sizeof(Block) + used_.capacity() * sizeof(uint32_t);
  }

 private:
  size_t indexOf(uint64_t key) const {
    return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_) & mask_;
  }
  void allocate(size_t capacity) {
    slots_.assign(capacity, Block{});
    mask_ = capacity - 1;
    shift_ = 64;
    for (size_t c = capacity; c > 1; c >>= 1) --shift_;
  }
  void grow() {
    std::vector<Block> old;
    old.swap(slots_);
    const uint64_t gen = generation_;
    allocate(old.size() * 2);
    generation_ = 1;
    used_.clear();
    for (const Block& b : old) {
      if ((b.tagged >> 48) != gen) continue;
      Block& nb = block(b.tagged & kKeyMask);
      for (int c = 0; c < 8; ++c) nb.entries[c] = b.entries[c];
    }
  }

  std::vector<Block> slots_;
  std::vector<uint32_t> used_;  // slots used in this scan
  uint32_t generation_ = 1;
  size_t mask_ = 0;
  unsigned shift_ = 52;
};

}  // namespace cndt::detail
