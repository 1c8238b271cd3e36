#pragma once
// Blocks of 4x4x4 voxels, the unit of the ray step's scan tables and of the
// cell index's block masks: a block key is a voxel key with every coordinate
// divided by 4, packed as packKey packs keys, and a voxel's place in its
// block is the low six bits of its Morton code (x in bit 0, y in bit 1, z in
// bit 2, then the same one level up).

#include "FlatKeyMap.h"

namespace cndt::detail {

inline uint64_t blockKeyOf(const octomap::OcTreeKey& k) {
  return static_cast<uint64_t>(k[0] >> 2) | (static_cast<uint64_t>(k[1] >> 2) << 16) |
         (static_cast<uint64_t>(k[2] >> 2) << 32);
}
/// The block key of a packed voxel key.
inline uint64_t blockKeyOfPacked(uint64_t packed) { return (packed >> 2) & 0x3FFF3FFF3FFFull; }

inline unsigned voxelInBlock(const octomap::OcTreeKey& k) {
  const unsigned x = k[0] & 3u, y = k[1] & 3u, z = k[2] & 3u;
  return (x & 1u) | ((y & 1u) << 1) | ((z & 1u) << 2) | ((x & 2u) << 2) | ((y & 2u) << 3) | ((z & 2u) << 4);
}

/// voxelInBlock of the neighbour one step (+1 if up, else -1) along `axis`
/// of voxel v: the axis's two bits of v (bit axis and bit axis + 3) count as
/// a two-bit number, carried or borrowed across the bits between. It wraps
/// (3 -> 0 or 0 -> 3) exactly when the step leaves the block.
inline unsigned stepInBlock(unsigned v, int axis, bool up) {
  const unsigned m = 9u << axis;
  const unsigned bits = up ? ((v | ~m) + (1u << axis)) & m : ((v & m) - (1u << axis)) & m;
  return bits | (v & ~m);
}

/// The key of voxel v of the block with key block_key.
inline octomap::OcTreeKey keyInBlock(uint64_t block_key, unsigned v) {
  auto axis = [&](unsigned a) {
    const unsigned base = static_cast<unsigned>((block_key >> (16 * a)) & 0xFFFF);
    return static_cast<octomap::key_type>(4 * base + ((v >> a) & 1u) + (((v >> (a + 3)) & 1u) << 1));
  };
  return octomap::OcTreeKey(axis(0), axis(1), axis(2));
}

}  // namespace cndt::detail
