#pragma once
// LSD radix sort of records by a 48-bit key (OcTree Morton codes), 16 bits
// a pass: linear in the number of records, where the per-scan update sorts
// hundreds of thousands of them. Stable.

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

/// The same, each pass split over `blocks` contiguous blocks run by
/// `parallel(n, body)`: per-block digit counts, prefix sums over (digit,
/// block), then each block scatters its items in order. Stable, so the
/// result is the same for any number of blocks.
template <typename T, typename KeyOf, typename Parallel>
void radixSort48(std::vector<T>& items, std::vector<T>& scratch, KeyOf keyOf, Parallel parallel,
                 size_t blocks) {
  if (blocks <= 1 || items.size() < 4 * 65536) {
    radixSort48(items, scratch, keyOf);
    return;
  }
  reserveWithHeadroom(scratch, items.size());
  scratch.resize(items.size());
  const size_t n = items.size();
  std::vector<std::vector<uint32_t>> count(blocks, std::vector<uint32_t>(1u << 16));
  auto range = [&](size_t b) { return std::pair<size_t, size_t>{b * n / blocks, (b + 1) * n / blocks}; };
  for (unsigned pass = 0; pass < 3; ++pass) {
    const unsigned shift = 16u * pass;
    parallel(blocks, [&](size_t b) {
      std::fill(count[b].begin(), count[b].end(), 0u);
      const auto [lo, hi] = range(b);
      for (size_t i = lo; i < hi; ++i) ++count[b][(keyOf(items[i]) >> shift) & 0xFFFFu];
    });
    uint32_t sum = 0;
    for (size_t d = 0; d < (1u << 16); ++d)
      for (size_t b = 0; b < blocks; ++b) {
        const uint32_t c = count[b][d];
        count[b][d] = sum;
        sum += c;
      }
    parallel(blocks, [&](size_t b) {
      const auto [lo, hi] = range(b);
      for (size_t i = lo; i < hi; ++i) scratch[count[b][(keyOf(items[i]) >> shift) & 0xFFFFu]++] = items[i];
    });
    items.swap(scratch);
  }
}

}  // namespace cndt::detail
