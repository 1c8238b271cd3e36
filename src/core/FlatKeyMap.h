#pragma once
// An open-addressing hash map from OcTreeKey to a small value, for the two
// hot lookups of the update: the per-scan evidence accumulator and the
// key -> cell index of payload cells. Linear probing on a power-of-two
// table with backward-shift deletion (no tombstones), so lookups stay short
// over months of inserts and erases. Internal to the library.

// OcTreeKey.h needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace cndt::detail {

inline uint64_t packKey(const octomap::OcTreeKey& k) {
  return static_cast<uint64_t>(k[0]) | (static_cast<uint64_t>(k[1]) << 16) |
         (static_cast<uint64_t>(k[2]) << 32);
}
inline octomap::OcTreeKey unpackKey(uint64_t p) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(p & 0xFFFF),
                            static_cast<octomap::key_type>((p >> 16) & 0xFFFF),
                            static_cast<octomap::key_type>((p >> 32) & 0xFFFF));
}

template <typename V>
class FlatKeyMap {
 public:
  static constexpr uint64_t kEmpty = ~0ull;  // never a packed 48-bit key

  struct Slot {
    uint64_t key = kEmpty;
    V value{};
  };

  explicit FlatKeyMap(size_t expected = 16) { rehash(capacityFor(expected)); }

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

  /// The value of `key`, default-constructed if it was absent.
  V& operator[](uint64_t key) {
    if ((size_ + 1) * 4 > slots_.size() * 3) rehash(slots_.size() * 2);
    size_t i = indexOf(key);
    while (slots_[i].key != kEmpty) {
      if (slots_[i].key == key) return slots_[i].value;
      i = (i + 1) & mask_;
    }
    slots_[i].key = key;
    slots_[i].value = V{};
    ++size_;
    return slots_[i].value;
  }

  const V* find(uint64_t key) const {
    size_t i = indexOf(key);
    while (slots_[i].key != kEmpty) {
      if (slots_[i].key == key) return &slots_[i].value;
      i = (i + 1) & mask_;
    }
    return nullptr;
  }
  V* find(uint64_t key) { return const_cast<V*>(static_cast<const FlatKeyMap*>(this)->find(key)); }

  bool erase(uint64_t key) {
    size_t i = indexOf(key);
    while (slots_[i].key != key) {
      if (slots_[i].key == kEmpty) return false;
      i = (i + 1) & mask_;
    }
    // Backward-shift: pull later entries of the probe run into the hole.
    size_t hole = i;
    for (size_t j = (i + 1) & mask_; slots_[j].key != kEmpty; j = (j + 1) & mask_) {
      const size_t home = indexOf(slots_[j].key);
      const bool movable = (hole <= j) ? (home <= hole || home > j) : (home <= hole && home > j);
      if (movable) {
        slots_[hole] = std::move(slots_[j]);
        hole = j;
      }
    }
    slots_[hole].key = kEmpty;
    slots_[hole].value = V{};
    --size_;
    return true;
  }

  /// Empties the map, keeping at most `keep_capacity` slots allocated.
  void clear(size_t keep_capacity = 0) {
    if (keep_capacity != 0 && slots_.size() > capacityFor(keep_capacity)) {
      rehash(capacityFor(keep_capacity), /*keep=*/false);
      return;
    }
    if (size_ == 0) return;
    for (auto& s : slots_) {
      s.key = kEmpty;
      s.value = V{};
    }
    size_ = 0;
  }

  void reserve(size_t n) {
    if (capacityFor(n) > slots_.size()) rehash(capacityFor(n));
  }

  template <typename F>
  void forEach(F&& f) const {
    for (const auto& s : slots_)
      if (s.key != kEmpty) f(s.key, s.value);
  }
  template <typename F>
  void forEach(F&& f) {
    for (auto& s : slots_)
      if (s.key != kEmpty) f(s.key, s.value);
  }

  size_t memoryUsage() const { return slots_.capacity() * sizeof(Slot); }

 private:
  static size_t capacityFor(size_t n) {
    size_t c = 16;
    while (c * 3 < n * 4 + 4) c *= 2;
    return c;
  }
  size_t indexOf(uint64_t key) const {
    // Fibonacci hashing of the packed key; neighbouring voxels spread out.
    return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_) & mask_;
  }
  void rehash(size_t capacity, bool keep = true) {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(capacity, Slot{});
    mask_ = capacity - 1;
    shift_ = 64;
    for (size_t c = capacity; c > 1; c >>= 1) --shift_;
    size_ = 0;
    if (!keep) return;
    for (auto& s : old)
      if (s.key != kEmpty) (*this)[s.key] = std::move(s.value);
  }

  std::vector<Slot> slots_;
  size_t mask_ = 0;
  unsigned shift_ = 60;
  size_t size_ = 0;
};

}  // namespace cndt::detail
