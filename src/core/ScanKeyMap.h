#pragma once
// An insert-only open-addressing map from packed OcTreeKey to a small value,
// emptied in O(1) per scan by a generation stamp: the per-thread table of
// cells the scan's rays traverse. It keeps its capacity from scan to scan,
// so a steady stream of scans allocates (and page-faults) nothing.

#include <cstdint>
#include <utility>
#include <vector>

namespace cndt::detail {

template <typename V>
class ScanKeyMap {
 public:
  struct Slot {
    uint64_t key = 0;
    uint32_t generation = 0;  // valid iff == the map's generation
    V value{};
  };

  ScanKeyMap() { allocate(1u << 14); }

  /// Forgets every entry.
  void newScan() {
    size_ = 0;
    if (++generation_ == 0) {  // wrapped after 2^32 scans: really clear once
      for (Slot& s : slots_) s.generation = 0;
      generation_ = 1;
    }
  }

  /// The value of `key` and whether it was just inserted (value-initialised).
  std::pair<V*, bool> tryEmplace(uint64_t key) {
    if ((size_ + 1) * 4 > slots_.size() * 3) grow();
    size_t i = indexOf(key);
    for (;;) {
      Slot& s = slots_[i];
      if (s.generation != generation_) {
        s.key = key;
        s.generation = generation_;
        s.value = V{};
        ++size_;
        return {&s.value, true};
      }
      if (s.key == key) return {&s.value, false};
      i = (i + 1) & mask_;
    }
  }

  size_t size() const { return size_; }

  template <typename F>
  void forEach(F&& f) const {
    for (const Slot& s : slots_)
      if (s.generation == generation_) f(s.key, s.value);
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
    const uint32_t gen = generation_;
    allocate(old.size() * 2);
    generation_ = 1;
    size_ = 0;
    for (const Slot& s : old)
      if (s.generation == gen) *tryEmplace(s.key).first = s.value;
  }

  std::vector<Slot> slots_;
  uint32_t generation_ = 1;
  size_t size_ = 0;
  size_t mask_ = 0;
  unsigned shift_ = 50;
};

}  // namespace cndt::detail
