// OcTree's node API on a ClusteredNdtOcTree, used the way OcTree code uses
// it: nodes held as octomap::OcTreeNode* (what search() and the iterators
// give an OcTree user) and passed back into the tree. Each walk runs on an
// octomap::OcTree and on a ClusteredNdtOcTree in OctoMap mode, and the two
// must tell the same story.

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <set>
#include <string>
#include <vector>

#include "TempDir.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt {
namespace {

ClusteredNdtOcTree octoMapModeTree(double res) {
  ClusteredNdtOcTree tree(res);
  tree.setUpdateMode(UpdateMode::OctoMap);
  return tree;
}

// Fills the eight cells under one depth-15 node without pruning (lazy),
// then prunes, expands and prunes that node again through OcTreeNode*.
// Returns what an OcTree user would look at along the way.
template <class Tree>
std::vector<double> pruneAndExpandOneNode(Tree& tree) {
  std::vector<double> seen;
  octomap::OcTreeKey base;
  EXPECT_TRUE(tree.coordToKeyChecked(octomap::point3d(0.35f, -0.25f, 1.05f), base));
  for (unsigned i = 0; i < 3; ++i) base[i] = static_cast<octomap::key_type>(base[i] & ~1u);
  for (unsigned i = 0; i < 8; ++i) {
    octomap::OcTreeKey k = base;
    for (unsigned a = 0; a < 3; ++a) k[a] = static_cast<octomap::key_type>(k[a] + ((i >> a) & 1u));
    tree.updateNode(k, true, true);
  }
  tree.updateInnerOccupancy();
  seen.push_back(static_cast<double>(tree.size()));

  octomap::OcTreeNode* parent = tree.search(base, 15);
  EXPECT_NE(parent, nullptr);
  EXPECT_TRUE(tree.nodeHasChildren(parent));
  for (unsigned i = 0; i < 8; ++i) {
    EXPECT_TRUE(tree.nodeChildExists(parent, i));
    const octomap::OcTreeNode* child = tree.getNodeChild(parent, i);
    EXPECT_FALSE(tree.nodeHasChildren(child));
    seen.push_back(child->getLogOdds());
  }
  seen.push_back(tree.isNodeCollapsible(parent));
  seen.push_back(tree.pruneNode(parent));
  seen.push_back(static_cast<double>(tree.size()));
  seen.push_back(tree.nodeHasChildren(parent));
  seen.push_back(parent->getLogOdds());
  EXPECT_EQ(tree.search(base), parent);  // the pruned node answers for its cells

  tree.expandNode(parent);
  seen.push_back(static_cast<double>(tree.size()));
  for (unsigned i = 0; i < 8; ++i) seen.push_back(tree.getNodeChild(parent, i)->getLogOdds());
  // One child differs: the node no longer collapses.
  octomap::OcTreeNode* first = tree.getNodeChild(parent, 0);
  tree.integrateMiss(first);
  seen.push_back(first->getLogOdds());
  seen.push_back(tree.isNodeCollapsible(parent));
  seen.push_back(tree.pruneNode(parent));
  tree.updateNodeLogOdds(first, tree.getProbHitLog() - tree.getProbMissLog());
  tree.integrateHit(tree.getNodeChild(parent, 1));
  tree.nodeToMaxLikelihood(first);
  tree.nodeToMaxLikelihood(*tree.getNodeChild(parent, 1));
  seen.push_back(first->getLogOdds());
  seen.push_back(tree.getNodeChild(parent, 1)->getLogOdds());
  // A whole child deleted through the base pointer, then recreated.
  tree.deleteNodeChild(parent, 7);
  seen.push_back(tree.nodeChildExists(parent, 7));
  seen.push_back(static_cast<double>(tree.size()));
  octomap::OcTreeNode* again = tree.createNodeChild(parent, 7);
  again->setLogOdds(tree.getClampingThresMaxLog());
  seen.push_back(static_cast<double>(tree.size()));
  return seen;
}

TEST(OcTreeNodeApi, PruningAndExpandingThroughOcTreeNodePointersAsOcTreeDoes) {
  octomap::OcTree reference(0.1);
  ClusteredNdtOcTree tree = octoMapModeTree(0.1);
  const std::vector<double> expected = pruneAndExpandOneNode(reference);
  const std::vector<double> ours = pruneAndExpandOneNode(tree);
  EXPECT_EQ(ours, expected);
  ASSERT_GE(expected.size(), 14u);
  EXPECT_EQ(expected[9], 1.0);   // collapsible
  EXPECT_EQ(expected[10], 1.0);  // pruned
  EXPECT_EQ(expected[11], expected[0] - 8.0);
  EXPECT_EQ(tree.size(), reference.size());
  EXPECT_EQ(tree.calcNumNodes(), tree.size());
}

// OcTree-style recursion over the tree through OcTreeNode*, as code written
// for OcTree walks it (getRoot, nodeHasChildren, nodeChildExists, getNodeChild).
template <class Tree>
void countRecurs(const Tree& tree, const octomap::OcTreeNode* node, unsigned depth, std::vector<size_t>& per_depth) {
  ++per_depth[depth];
  if (!tree.nodeHasChildren(node)) return;
  for (unsigned i = 0; i < 8; ++i)
    if (tree.nodeChildExists(node, i)) countRecurs(tree, tree.getNodeChild(node, i), depth + 1, per_depth);
}

// Expands every pruned leaf above `depth` that a leaf iterator visits, one
// level per pass, as a user expanding part of a map would.
template <class Tree>
size_t expandLeavesAbove(Tree& tree, unsigned depth) {
  size_t expanded = 0;
  for (;;) {
    std::vector<octomap::OcTreeNode*> pruned;
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
      if (it.getDepth() < depth) pruned.push_back(&*it);
    if (pruned.empty()) return expanded;
    for (octomap::OcTreeNode* node : pruned) tree.expandNode(node);
    expanded += pruned.size();
  }
}

TEST(OcTreeNodeApi, IteratorWalksThatExpandNodesMatchOcTree) {
  const std::string bt = test::dataPath("octomap/geb079.bt");
  octomap::OcTree reference(bt);
  ClusteredNdtOcTree tree(bt);
  ASSERT_GT(reference.size(), 1000u);
  ASSERT_EQ(tree.size(), reference.size());
  const size_t expanded = expandLeavesAbove(reference, 15);
  EXPECT_GT(expanded, 100u);
  EXPECT_EQ(expandLeavesAbove(tree, 15), expanded);
  ASSERT_EQ(tree.size(), reference.size());
  std::vector<size_t> ours(17, 0), theirs(17, 0);
  countRecurs(tree, tree.getRoot(), 0, ours);
  countRecurs(reference, reference.getRoot(), 0, theirs);
  EXPECT_EQ(ours, theirs);
  auto a = tree.begin_leafs();
  auto b = reference.begin_leafs();
  for (; a != tree.end_leafs() && b != reference.end_leafs(); ++a, ++b) {
    ASSERT_EQ(a.getKey(), b.getKey());
    ASSERT_EQ(a.getDepth(), b.getDepth());
    ASSERT_EQ(a->getLogOdds(), b->getLogOdds());
  }
  EXPECT_TRUE(a == tree.end_leafs() && b == reference.end_leafs());
  tree.prune();
  reference.prune();
  EXPECT_EQ(tree.size(), reference.size());
}

// A cell with a payload (here labels from a labelled OctoMap-mode scan)
// must neither collapse into its parent nor be expanded.
TEST(OcTreeNodeApi, CellsWithAPayloadNeitherCollapseNorExpand) {
  ClusteredNdtOcTree tree = octoMapModeTree(0.2);
  octomap::Pointcloud points;
  std::vector<uint32_t> labels;
  // Eight hits fill the eight cells of one depth-15 node.
  for (unsigned i = 0; i < 8; ++i) {
    points.push_back(0.1f + 0.2f * static_cast<float>(i & 1u), 4.1f + 0.2f * static_cast<float>((i >> 1) & 1u),
                     0.1f + 0.2f * static_cast<float>((i >> 2) & 1u));
    labels.push_back(makeLabel(10, 0));
  }
  for (int scan = 0; scan < 3; ++scan) tree.insertPointCloud(points, labels, octomap::point3d(0, 0, 0.1f));
  octomap::OcTreeKey key;
  ASSERT_TRUE(tree.coordToKeyChecked(points[0], key));
  octomap::OcTreeNode* parent = tree.search(key, 15);
  ASSERT_NE(parent, nullptr);
  ASSERT_TRUE(tree.nodeHasChildren(parent));
  const size_t payloads = tree.payloadCellCount();
  EXPECT_EQ(payloads, 8u);
  EXPECT_FALSE(tree.isNodeCollapsible(parent));
  EXPECT_FALSE(tree.pruneNode(parent));
  tree.prune();
  EXPECT_EQ(tree.payloadCellCount(), payloads);
  octomap::OcTreeNode* cell = tree.search(key);
  ASSERT_NE(cell, nullptr);
  EXPECT_THROW(tree.expandNode(cell), std::invalid_argument);
  EXPECT_EQ(tree.findCell(key), cell);
}

// Deleting a child through the base pointer takes the payload cells below
// it out of the cell and cluster indices, so later updates never reach a
// freed node (AddressSanitizer checks), and frees the whole subtree.
TEST(OcTreeNodeApi, DeletingAChildWithPayloadsKeepsTheIndicesConsistent) {
  ClusteredNdtOcTree tree(0.2);  // c-ndt-om: clusters form
  octomap::Pointcloud points;
  std::vector<uint32_t> labels;
  for (int x = 0; x < 10; ++x)
    for (int z = 0; z < 6; ++z) {
      points.push_back(6.0f + 0.2f * static_cast<float>(x), 1.0f, 0.1f + 0.2f * static_cast<float>(z));
      labels.push_back(makeLabel(10, 1));
    }
  for (int scan = 0; scan < 3; ++scan) tree.insertPointCloud(points, labels, octomap::point3d(0, 0, 1.0f));
  ASSERT_GT(tree.clusters().count(), 0u);
  const size_t payloads = tree.payloadCellCount();
  octomap::OcTreeKey key;
  ASSERT_TRUE(tree.coordToKeyChecked(points[0], key));
  ASSERT_NE(tree.findCell(key), nullptr);
  // The depth-12 node above the first cell, and the child holding it.
  octomap::OcTreeNode* node = tree.search(key, 12);
  ASSERT_NE(node, nullptr);
  const unsigned child = octomap::computeChildIdx(key, 16 - 13);
  ASSERT_TRUE(tree.nodeChildExists(node, child));
  const size_t size_before = tree.size();
  tree.deleteNodeChild(node, child);
  EXPECT_FALSE(tree.nodeChildExists(node, child));
  EXPECT_EQ(tree.findCell(key), nullptr);
  EXPECT_LT(tree.payloadCellCount(), payloads);
  EXPECT_LT(tree.size(), size_before - 1);  // the subtree went too
  EXPECT_EQ(tree.calcNumNodes(), tree.size());
  // Every cluster's members are live cells, and every clustered cell is a member.
  std::set<uint32_t> ids;
  size_t clustered = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    if (it->getClusterId() != 0) ++clustered, ids.insert(it->getClusterId());
  size_t members = 0;
  for (uint32_t id : ids) {
    for (const auto& k : tree.clusters().cluster(id).members) ASSERT_NE(tree.findCell(k), nullptr);
    members += tree.clusters().cluster(id).members.size();
  }
  EXPECT_EQ(members, clustered);
  EXPECT_EQ(tree.clusters().count(), ids.size());
  tree.insertPointCloud(points, labels, octomap::point3d(0, 0, 1.0f));
  EXPECT_NE(tree.findCell(key), nullptr);
}

}  // namespace
}  // namespace cndt
