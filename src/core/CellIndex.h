#pragma once
// The cell index: packed key -> node for every leaf that holds a payload
// (the ray step looks cells up in it instead of descending the tree), and
// the bookkeeping that keeps it and the cluster index in step when a cell
// loses its payload.

#include <cstdint>

#include <octomap/OcTreeKey.h>

#include "BlockMaskedMap.h"
#include "FlatKeyMap.h"
#include "cndt_octomap/ClusterIndex.h"
#include "cndt_octomap/ClusteredNdtOcTreeNode.h"

namespace cndt::detail {

/// Packed key -> node of every payload cell, with the block masks the ray
/// step reads once per block.
using CellIndex = BlockMaskedMap<ClusteredNdtOcTreeNode*>;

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
