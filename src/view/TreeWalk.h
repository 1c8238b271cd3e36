#pragma once
// Depth-first walks over a ClusteredNdtOcTree in the order every table of
// the view module uses: children 0 to 7 (child index bit 0 = x, bit 1 = y,
// bit 2 = z), so leaves come out in Morton order of their keys. Each node is
// named by its first finest key (the corner with the smallest key).

#include <array>
#include <cstdint>

#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::view::detail {

using Key0 = std::array<uint16_t, 3>;

/// First finest key of child `i` of the node at `depth` whose first key is `parent`.
inline Key0 childKey0(const Key0& parent, unsigned depth, unsigned i) {
  const uint16_t half = static_cast<uint16_t>(1u << (15u - depth));  // child edge in finest cells
  Key0 k = parent;
  for (unsigned axis = 0; axis < 3; ++axis)
    if (i & (1u << axis)) k[axis] = static_cast<uint16_t>(k[axis] + half);
  return k;
}

/// Calls leaf(node, key0, depth) for every leaf below `node`.
template <typename LeafFn>
void walkLeaves(const ClusteredNdtOcTree& tree, const ClusteredNdtOcTreeNode* node, const Key0& key0,
                unsigned depth, LeafFn& leaf) {
  if (!tree.nodeHasChildren(node)) {
    leaf(*node, key0, depth);
    return;
  }
  for (unsigned i = 0; i < 8; ++i)
    if (tree.nodeChildExists(node, i))
      walkLeaves(tree, tree.getNodeChild(node, i), childKey0(key0, depth, i), depth + 1, leaf);
}

template <typename LeafFn>
void walkLeaves(const ClusteredNdtOcTree& tree, LeafFn&& leaf) {
  if (const ClusteredNdtOcTreeNode* root = tree.getRoot()) walkLeaves(tree, root, Key0{0, 0, 0}, 0, leaf);
}

}  // namespace cndt::view::detail
