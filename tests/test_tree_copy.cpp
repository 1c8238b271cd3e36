// Copies, pruning and expansion: the OctoMap pitfalls the tree avoids.
// (Run under AddressSanitizer in CI: a sliced child or a shared payload
// shows up there as a bad access or a double free.)

#include <gtest/gtest.h>

#include <sstream>

#include "SyntheticScene.h"
#include "TempDir.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt {
namespace {

ClusteredNdtOcTree sceneMap(int scans) {
  test::Scene scene;
  scene.boxes.push_back(test::carBox(8.0, 4.0, makeLabel(10, 1)));
  scene.boxes.push_back({Eigen::Vector3d(-5, 12, 0), Eigen::Vector3d(25, 12.5, 4), makeLabel(50, 0)});
  ClusteredNdtOcTree tree(0.4);
  tree.setUpdateMode(UpdateMode::NdtOm);
  for (int i = 0; i < scans; ++i) {
    const auto scan = test::castScan(scene, Eigen::Vector3d(i * 0.8, 0.0, 1.7));
    tree.insertPointCloud(scan.points, scan.labels, scan.origin);
  }
  return tree;
}

std::string bytesOf(const ClusteredNdtOcTree& t) {
  std::ostringstream s;
  t.write(s);
  return s.str();
}

double totalPoints(const ClusteredNdtOcTree& t) {
  double n = 0;
  for (auto it = t.begin_leafs(); it != t.end_leafs(); ++it) n += it->getPointCount();
  return n;
}

TEST(TreeCopy, CopyConstructorDeepCopiesNodesAndPayloads) {
  ClusteredNdtOcTree original = sceneMap(3);
  ASSERT_GT(original.payloadCellCount(), 100u);
  const ClusteredNdtOcTree copy(original);
  EXPECT_TRUE(copy == original);
  EXPECT_EQ(copy.payloadCellCount(), original.payloadCellCount());
  const std::string copy_bytes = bytesOf(copy);
  // Every copied leaf is a full ClusteredNdtOcTreeNode with its own payload.
  for (auto it = copy.begin_leafs(); it != copy.end_leafs(); ++it) {
    if (!it->hasPayload()) continue;
    const auto* theirs = original.search(it.getKey());
    ASSERT_NE(theirs, nullptr);
    EXPECT_NE(theirs->payload(), it->payload());
    EXPECT_EQ(theirs->getMean(), it->getMean());
  }
  // Changing the original leaves the copy alone, and the other way round.
  const auto scan = test::castScan(test::Scene{}, Eigen::Vector3d(3.0, 0.0, 1.7));
  original.insertPointCloud(scan.points, scan.labels, scan.origin);
  EXPECT_FALSE(copy == original);
  EXPECT_EQ(bytesOf(copy), copy_bytes);
}

TEST(TreeCopy, AssignmentDeepCopiesAndReplaces) {
  const ClusteredNdtOcTree source = sceneMap(2);
  ClusteredNdtOcTree target = sceneMap(4);
  target.setUpdateMode(UpdateMode::OctoMap);
  target = source;
  EXPECT_TRUE(target == source);
  EXPECT_EQ(target.getUpdateMode(), UpdateMode::NdtOm);
  EXPECT_EQ(target.payloadCellCount(), source.payloadCellCount());
  // The assigned tree keeps working: its cell index names its own nodes.
  const auto scan = test::castScan(test::Scene{}, Eigen::Vector3d(1.0, 0.0, 1.7));
  target.insertPointCloud(scan.points, scan.labels, scan.origin);
  EXPECT_FALSE(target == source);
  target = target;  // self-assignment is harmless
  ClusteredNdtOcTree reloaded(0.1);
  reloaded = target;
  EXPECT_TRUE(reloaded == target);
}

// Eight sibling leaves with equal log-odds: OctoMap would collapse them.
std::vector<octomap::OcTreeKey> siblings(const ClusteredNdtOcTree& tree) {
  octomap::OcTreeKey base;
  EXPECT_TRUE(tree.coordToKeyChecked(octomap::point3d(10.1f, 10.1f, 0.1f), base));
  for (int a = 0; a < 3; ++a) base[a] = static_cast<octomap::key_type>(base[a] & ~1u);
  std::vector<octomap::OcTreeKey> keys;
  for (int i = 0; i < 8; ++i)
    keys.emplace_back(static_cast<octomap::key_type>(base[0] + (i & 1)),
                      static_cast<octomap::key_type>(base[1] + ((i >> 1) & 1)),
                      static_cast<octomap::key_type>(base[2] + ((i >> 2) & 1)));
  return keys;
}

TEST(TreePruning, OnlyPayloadFreeLeavesCollapse) {
  ClusteredNdtOcTree tree(0.5);
  tree.setUpdateMode(UpdateMode::NdtOm);
  NdtSensorModel model;
  model.min_range_m = 0.0;
  tree.setSensorModel(model);
  const auto keys = siblings(tree);
  // Points in all eight siblings: each becomes a cell with a payload.
  octomap::Pointcloud pc;
  std::vector<uint32_t> labels;
  for (const auto& k : keys) {
    const octomap::point3d c = tree.keyToCoord(k);
    for (int j = 0; j < 5; ++j) {
      pc.push_back(c.x() + 0.02f * j, c.y() - 0.01f * j, c.z() + 0.015f * j);
      labels.push_back(makeLabel(10, 2));
    }
  }
  tree.insertPointCloud(pc, labels, octomap::point3d(10.5f, 10.5f, 30.0f));
  for (const auto& k : keys) tree.setNodeValue(k, 3.0f);  // equal log-odds everywhere
  const double points_before = totalPoints(tree);
  tree.prune();
  for (const auto& k : keys) {
    const auto* node = tree.search(k);
    ASSERT_NE(node, nullptr);
    EXPECT_TRUE(node->hasPayload());
  }
  size_t depth16 = 0;
  for (auto it = tree.begin_leafs_bbx(keys[0], keys[7]); it != tree.end_leafs_bbx(); ++it)
    depth16 += it.getDepth() == 16;
  EXPECT_EQ(depth16, 8u);
  EXPECT_EQ(totalPoints(tree), points_before);
  // Clear the payloads (as a free update does) and the same siblings collapse.
  for (const auto& k : keys) tree.deleteNode(k);
  for (const auto& k : keys) tree.setNodeValue(k, 3.0f);
  tree.prune();
  EXPECT_EQ(tree.search(keys[0])->getLogOdds(), 3.0f);
  size_t leaves = 0;
  for (auto it = tree.begin_leafs_bbx(keys[0], keys[7]); it != tree.end_leafs_bbx(); ++it) {
    ++leaves;
    EXPECT_LT(it.getDepth(), 16u);
  }
  EXPECT_EQ(leaves, 1u);
}

TEST(TreePruning, ExpandDoesNotMultiplyCounts) {
  ClusteredNdtOcTree tree = sceneMap(3);
  tree.prune();
  const double points = totalPoints(tree);
  const size_t payloads = tree.payloadCellCount();
  const size_t leaves_before = tree.getNumLeafNodes();
  tree.expand();
  EXPECT_GT(tree.getNumLeafNodes(), leaves_before);  // pruned free space did expand
  EXPECT_EQ(totalPoints(tree), points);
  size_t with_payload = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) with_payload += it->hasPayload();
  EXPECT_EQ(with_payload, payloads);
  EXPECT_EQ(tree.payloadCellCount(), payloads);
}

TEST(TreeExport, WritingNeverModifiesAnNdtMap) {
  ClusteredNdtOcTree tree = sceneMap(3);  // writeBinary thresholds and prunes in OctoMap mode only
  const ClusteredNdtOcTree before(tree);
  test::TempDir dir;
  tree.write(dir.file("a.ot"));
  tree.writeBinary(dir.file("a.bt"));
  tree.writeBinaryConst(dir.file("b.bt"));
  std::ostringstream s1, s2;
  tree.writeBinary(s1);
  tree.write(s2);
  EXPECT_TRUE(tree == before);
}

TEST(TreeDelete, DeletingNodesKeepsTheIndicesConsistent) {
  ClusteredNdtOcTree tree = sceneMap(2);
  const size_t payloads = tree.payloadCellCount();
  octomap::OcTreeKey key;
  bool found = false;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs() && !found; ++it)
    if (it->hasPayload()) key = it.getKey(), found = true;
  ASSERT_TRUE(found);
  tree.deleteNode(key, 14);  // a whole subtree
  EXPECT_LT(tree.payloadCellCount(), payloads);
  EXPECT_EQ(tree.findCell(key), nullptr);
  // The map keeps updating without touching freed nodes (ASan checks).
  const auto scan = test::castScan(test::Scene{}, Eigen::Vector3d(0.5, 0.0, 1.7));
  tree.insertPointCloud(scan.points, scan.labels, scan.origin);
  tree.clear();
  EXPECT_EQ(tree.payloadCellCount(), 0u);
  tree.insertPointCloud(scan.points, scan.labels, scan.origin);
  EXPECT_GT(tree.payloadCellCount(), 0u);
}

}  // namespace
}  // namespace cndt
