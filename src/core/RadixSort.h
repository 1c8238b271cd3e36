#pragma once
// Sorting helpers of the per-scan update: linear-time radix sort by Morton
// code, and buffer growth that settles after a few scans.

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace cndt::detail {

/// Reserves at least `n`, with room to spare when it must grow, so that the
/// per-scan buffers stop reallocating (and page-faulting) after a few scans.
template <typename T>
void reserveWithHeadroom(std::vector<T>& v, size_t n) {
  if (v.capacity() < n) v.reserve(n + n / 2);
}

/// LSD radix sort of `items` by the low `key_bits` bits of keyOf(item),
/// 11 bits a pass (2048 counters: cheap to clear for the few thousand to
/// tens of thousands of records a thread sorts per scan). Stable.
template <typename T, typename KeyOf>
void radixSortByKey(std::vector<T>& items, std::vector<T>& scratch, KeyOf keyOf, unsigned key_bits) {
  if (items.size() < 2) return;
  constexpr unsigned kDigitBits = 11;
  constexpr uint64_t kDigitMask = (1u << kDigitBits) - 1;
  reserveWithHeadroom(scratch, items.size());
  scratch.resize(items.size());
  std::array<uint32_t, 1u << kDigitBits> count;
  for (unsigned shift = 0; shift < key_bits; shift += kDigitBits) {
    count.fill(0u);
    for (const T& t : items) ++count[(keyOf(t) >> shift) & kDigitMask];
    uint32_t sum = 0;
    for (uint32_t& c : count) {
      const uint32_t n = c;
      c = sum;
      sum += n;
    }
    for (const T& t : items) scratch[count[(keyOf(t) >> shift) & kDigitMask]++] = t;
    items.swap(scratch);
  }
}

}  // namespace cndt::detail
