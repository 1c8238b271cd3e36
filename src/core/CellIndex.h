#pragma once
// The cell index: packed key -> node for every leaf that holds a payload
// (the ray step looks cells up in it instead of descending the tree), and
// the bookkeeping that keeps it and the cluster index in step when a cell
// loses its payload.

#include <cstdint>

#include <octomap/OcTreeKey.h>

#include "FlatKeyMap.h"
#include "VoxelBlock.h"
#include "cndt_octomap/ClusterIndex.h"
#include "cndt_octomap/ClusteredNdtOcTreeNode.h"

namespace cndt::detail {

/// Packed key -> node of every payload cell, and beside it, per 4x4x4
/// block (VoxelBlock.h), a mask of the voxels that are in the index: a ray
/// crosses about a million voxels a scan at 0.2 m and almost none holds a
/// payload, so one probe per block answers for all its voxels.
class CellIndex {
 public:
  ClusteredNdtOcTreeNode* const* find(uint64_t packed) const { return nodes_.find(packed); }
  size_t size() const { return nodes_.size(); }

  void insert(uint64_t packed, ClusteredNdtOcTreeNode* node) {
    nodes_[packed] = node;
    blocks_[blockKeyOfPacked(packed)] |= uint64_t{1} << voxelInBlock(unpackKey(packed));
  }
  void erase(uint64_t packed) {
    if (!nodes_.erase(packed)) return;
    const uint64_t block = blockKeyOfPacked(packed);
    uint64_t* mask = blocks_.find(block);
    *mask &= ~(uint64_t{1} << voxelInBlock(unpackKey(packed)));
    if (*mask == 0) blocks_.erase(block);
  }
  /// Empties the index, keeping at most `keep_capacity` slots allocated.
  void clear(size_t keep_capacity = 0) {
    nodes_.clear(keep_capacity);
    blocks_.clear(keep_capacity);
  }

  /// Bit v set: voxel v of the block (voxelInBlock) is in the index.
  uint64_t blockMask(uint64_t block_key) const {
    const uint64_t* mask = blocks_.find(block_key);
    return mask ? *mask : 0;
  }

  template <typename F>
  void forEach(F&& f) const {
    nodes_.forEach(f);
  }
  size_t memoryUsage() const { return nodes_.memoryUsage() + blocks_.memoryUsage(); }

 private:
  FlatKeyMap<ClusteredNdtOcTreeNode*> nodes_;
  FlatKeyMap<uint64_t> blocks_;  // block key -> mask, only blocks with a voxel in the index
};

/// Takes `key` out of cluster `cluster` (0: none), releasing the cluster
/// when it has no member left.
inline void leaveClusterOf(ClusterIndex& clusters, uint32_t cluster, const octomap::OcTreeKey& key) {
  if (cluster == 0) return;
  const uint32_t root = clusters.find(cluster);
  clusters.removeMember(root, key);
  if (clusters.cluster(root).members.empty()) clusters.release(root);
}

/// Removes a payload cell from the cell index and its cluster and clears its
/// payload (the node itself stays). No effect on a key without a payload.
inline void forgetCell(CellIndex& cells, ClusterIndex& clusters, const octomap::OcTreeKey& key) {
  const uint64_t packed = packKey(key);
  auto* const* found = cells.find(packed);
  if (!found) return;
  ClusteredNdtOcTreeNode* node = *found;
  if (const NdtCell* cell = node->payload()) leaveClusterOf(clusters, cell->cluster, key);
  node->clearPayload();
  cells.erase(packed);
}

}  // namespace cndt::detail
