#pragma once
// An insert-only open-addressing map from packed OcTreeKey (48 bits) to a
// small value, emptied in O(1) per scan by a generation stamp kept in the
// key's top 16 bits: the per-thread table of cells the scan's rays traverse.
// It keeps its capacity from scan to scan, so a steady stream of scans
// allocates (and page-faults) nothing.

#include <cstdint>
#include <utility>
#include <vector>

namespace cndt::detail {

template <typename V>
class ScanKeyMap {
 public:
  struct Slot {
    uint64_t tagged_key = 0;  // generation << 48 | key; valid iff the generation is current
    V value{};
  };
  static constexpr uint64_t kKeyMask = (uint64_t{1} << 48) - 1;

  ScanKeyMap() { allocate(1u << 14); }

  /// Forgets every entry.
  void newScan() {
    size_ = 0;
    if (++generation_ == (1u << 16)) {  // wrapped after 65535 scans: really clear once
      for (Slot& s : slots_) s.tagged_key = 0;
      generation_ = 1;
    }
  }

  /// The value of `key` and whether it was just inserted (value-initialised).
  std::pair<V*, bool> tryEmplace(uint64_t key) {
    if ((size_ + 1) * 4 > slots_.size() * 3) grow();
    const uint64_t tagged = (static_cast<uint64_t>(generation_) << 48) | key;
    size_t i = indexOf(key);
    for (;;) {
      Slot& s = slots_[i];
      if ((s.tagged_key >> 48) != generation_) {
        s.tagged_key = tagged;
        s.value = V{};
        ++size_;
        return {&s.value, true};
      }
      if (s.tagged_key == tagged) return {&s.value, false};
      i = (i + 1) & mask_;
    }
  }

  size_t size() const { return size_; }

  template <typename F>
  void forEach(F&& f) const {
    for (const Slot& s : slots_)
      if ((s.tagged_key >> 48) == generation_) f(s.tagged_key & kKeyMask, s.value);
  }

  size_t memoryUsage() const { return slots_.capacity() * sizeof(Slot); }

 private:
  size_t indexOf(uint64_t key) const {
    return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_) & mask_;
  }
  void allocate(size_t capacity) {
    slots_.assign(capacity, Slot{});
    mask_ = capacity - 1;
    shift_ = 64;
    for (size_t c = capacity; c > 1; c >>= 1) --shift_;
  }
  void grow() {
    std::vector<Slot> old;
    old.swap(slots_);
    const uint64_t gen = generation_;
    allocate(old.size() * 2);
    generation_ = 1;
    size_ = 0;
    for (const Slot& s : old)
      if ((s.tagged_key >> 48) == gen) *tryEmplace(s.tagged_key & kKeyMask).first = s.value;
  }

  std::vector<Slot> slots_;
  uint32_t generation_ = 1;
  size_t size_ = 0;
  size_t mask_ = 0;
  unsigned shift_ = 50;
};

}  // namespace cndt::detail
