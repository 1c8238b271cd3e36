#pragma once
// LSD radix sort of records by a 48-bit key (OcTree Morton codes), 16 bits
// a pass: linear in the number of records, where the per-scan update sorts
// hundreds of thousands of them. Stable.

#include <array>
#include <cstdint>
#include <vector>

namespace cndt::detail {

/// Reserves at least `n`, with room to spare when it must grow, so that the
/// per-scan buffers stop reallocating (and page-faulting) after a few scans.
template <typename T>
void reserveWithHeadroom(std::vector<T>& v, size_t n) {
  if (v.capacity() < n) v.reserve(n + n / 2);
}

template <typename T, typename KeyOf>
void radixSort48(std::vector<T>& items, std::vector<T>& scratch, KeyOf keyOf) {
  if (items.size() < 2) return;
  reserveWithHeadroom(scratch, items.size());
  scratch.resize(items.size());
  std::vector<uint32_t> count(1u << 16);
  for (unsigned pass = 0; pass < 3; ++pass) {
    const unsigned shift = 16u * pass;
    std::fill(count.begin(), count.end(), 0u);
    for (const T& t : items) ++count[(keyOf(t) >> shift) & 0xFFFFu];
    uint32_t sum = 0;
    for (uint32_t& c : count) {
      const uint32_t n = c;
      c = sum;
      sum += n;
    }
    for (const T& t : items) scratch[count[(keyOf(t) >> shift) & 0xFFFFu]++] = t;
    items.swap(scratch);
  }
}

}  // namespace cndt::detail
