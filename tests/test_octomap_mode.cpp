// In OctoMap mode a ClusteredNdtOcTree fed the same scans as an
// octomap::OcTree is the same map, node for node and byte for byte: that is
// what makes it a drop-in replacement and a fair baseline.

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <sstream>

#include "FileBytes.h"
#include "TempDir.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/io/KittiFormat.h"
#include "cndt_octomap/io/XyzSource.h"

namespace cndt {
namespace {

octomap::Pointcloud kittiScan(int frame, float dx) {
  char name[64];
  std::snprintf(name, sizeof(name), "semantickitti/sequences/00/velodyne/%06d.bin", frame);
  octomap::Pointcloud pc;
  for (const auto& p : io::readKittiBin(test::dataPath(name))) pc.push_back(p.x() + dx, p.y(), p.z());
  return pc;
}

template <class TreeA, class TreeB>
void expectSameNodes(const TreeA& a, const TreeB& b) {
  ASSERT_EQ(a.size(), b.size());
  auto ia = a.begin_tree(), ea = a.end_tree();
  auto ib = b.begin_tree(), eb = b.end_tree();
  size_t n = 0;
  for (; ia != ea && ib != eb; ++ia, ++ib, ++n) {
    ASSERT_EQ(ia.getDepth(), ib.getDepth()) << "node " << n;
    ASSERT_EQ(ia.getKey(), ib.getKey()) << "node " << n;
    ASSERT_EQ(ia->getLogOdds(), ib->getLogOdds()) << "node " << n;
  }
  EXPECT_TRUE(ia == ea && ib == eb);
  EXPECT_EQ(n, a.size());
}

std::string binaryOf(const octomap::OcTree& t) {
  std::ostringstream s;
  t.writeBinaryConst(s);
  return s.str();
}
std::string binaryOf(const ClusteredNdtOcTree& t) {
  std::ostringstream s;
  t.writeBinaryConst(s);
  return s.str();
}

class OctoMapModeOnKitti : public ::testing::TestWithParam<bool> {};

TEST_P(OctoMapModeOnKitti, EqualsOcTreeNodeForNodeAndByteForByte) {
  const bool discretize = GetParam();
  octomap::OcTree reference(0.6);
  ClusteredNdtOcTree tree(0.6);
  tree.setUpdateMode(UpdateMode::OctoMap);
  for (int frame = 0; frame < 4; ++frame) {
    const float dx = 0.7f * frame;  // the vehicle moves ~0.7 m per frame
    const octomap::Pointcloud pc = kittiScan(frame, dx);
    const octomap::point3d origin(dx, 0.0f, 0.0f);
    reference.insertPointCloud(pc, origin, 120.0, false, discretize);
    tree.insertPointCloud(pc, origin, 120.0, false, discretize);
  }
  expectSameNodes(tree, reference);
  EXPECT_EQ(tree.payloadCellCount(), 0u);  // unlabelled OctoMap mode stores no payload
  EXPECT_EQ(binaryOf(tree), binaryOf(reference));
  // writeBinary thresholds and prunes the map, then writes it, as OcTree's
  // does: the same bytes, and the same tree afterwards.
  const size_t unpruned = binaryOf(tree).size();
  std::ostringstream ours, theirs;
  tree.writeBinary(ours);
  reference.writeBinary(theirs);
  EXPECT_EQ(ours.str(), theirs.str());
  EXPECT_LT(ours.str().size(), unpruned);  // thresholding let nodes collapse
  expectSameNodes(tree, reference);
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutDiscretize, OctoMapModeOnKitti, ::testing::Bool());

// OctoMap's own ray test: rays from near the origin to a 2 m sphere, then
// writeBinary. The node counts after it are OcTree's; in the NDT modes the
// map is left as it is (its log-odds are the evidence later scans build on).
template <class Tree>
void castSphereRays(Tree& tree) {
  const octomap::point3d origin(0.01f, 0.01f, 0.02f);
  octomap::point3d surface(2.01f, 0.01f, 0.01f);
  for (int i = 0; i < 72; ++i) {
    for (int j = 0; j < 72; ++j) {
      tree.insertRay(origin, origin + surface);
      surface.rotate_IP(0, 0, 5.0 * M_PI / 180.0);
    }
    surface.rotate_IP(0, 5.0 * M_PI / 180.0, 0);
  }
}

TEST(OctoMapMode, WriteBinaryLeavesTheTreeOcTreeWouldHave) {
  octomap::OcTree reference(0.05);
  castSphereRays(reference);
  for (UpdateMode mode : {UpdateMode::OctoMap, UpdateMode::NdtOm, UpdateMode::ClusteredNdtOm}) {
    SCOPED_TRACE(toString(mode));
    ClusteredNdtOcTree tree(0.05);
    tree.setUpdateMode(mode);
    castSphereRays(tree);  // insertRay is OctoMap's update in every mode
    expectSameNodes(tree, reference);
    const ClusteredNdtOcTree before(tree);
    test::TempDir dir;
    octomap::OcTree written(reference);
    ASSERT_TRUE(written.writeBinary(dir.file("octree.bt")));
    ASSERT_TRUE(tree.writeBinary(dir.file("ours.bt")));
    EXPECT_EQ(test::readFile(dir.file("ours.bt")), test::readFile(dir.file("octree.bt")));
    ASSERT_LT(written.size(), reference.size());
    if (mode == UpdateMode::OctoMap) {
      EXPECT_EQ(tree.size(), written.size());
      EXPECT_EQ(tree.getNumLeafNodes(), written.getNumLeafNodes());
      expectSameNodes(tree, written);
    } else {
      EXPECT_TRUE(tree == before);
    }
  }
}

TEST(OctoMapMode, EqualsOcTreeOnTheOctoMapScanDat) {
  const io::Scan scan = io::XyzSource(test::dataPath("octomap/scan.dat.bz2")).read(0);
  ASSERT_EQ(scan.points.size(), 88206u);
  octomap::OcTree reference(0.1);
  ClusteredNdtOcTree tree(0.1);
  tree.setUpdateMode(UpdateMode::OctoMap);
  reference.insertPointCloud(scan.points, scan.origin);
  tree.insertPointCloud(scan.points, scan.origin);
  expectSameNodes(tree, reference);
  EXPECT_EQ(binaryOf(tree), binaryOf(reference));
  // Same queries: occupancy, ray casting.
  octomap::point3d end_a, end_b;
  const octomap::point3d dir(1.0f, 0.2f, 0.0f);
  const bool hit_a = tree.castRay(scan.origin, dir, end_a, true, 30.0);
  const bool hit_b = reference.castRay(scan.origin, dir, end_b, true, 30.0);
  EXPECT_EQ(hit_a, hit_b);
  EXPECT_EQ(end_a, end_b);
}

TEST(OctoMapMode, LabelledScansKeepOcTreeOccupancyAndCollectLabels) {
  const std::string seq = test::dataPath("semantickitti/sequences/00");
  octomap::OcTree reference(0.6);
  ClusteredNdtOcTree tree(0.6);
  tree.setUpdateMode(UpdateMode::OctoMap);
  for (int frame = 0; frame < 3; ++frame) {
    const float dx = 0.7f * frame;
    const octomap::Pointcloud pc = kittiScan(frame, dx);
    char name[64];
    std::snprintf(name, sizeof(name), "/labels/%06d.label", frame);
    const auto labels = io::readKittiLabels(seq + name, static_cast<long long>(pc.size()));
    const octomap::point3d origin(dx, 0.0f, 0.0f);
    reference.insertPointCloud(pc, origin, 120.0);
    tree.insertPointCloud(pc, labels, origin, 120.0);
  }
  // Every leaf of OcTree's map has the same log-odds in ours (ours keeps
  // labelled cells unpruned, so compare by query rather than by structure).
  size_t compared = 0, labelled = 0;
  for (auto it = reference.begin_leafs(); it != reference.end_leafs(); ++it) {
    if (it.getDepth() != 16) continue;
    const auto* node = tree.search(it.getKey());
    ASSERT_NE(node, nullptr);
    ASSERT_EQ(node->getLogOdds(), it->getLogOdds());
    ++compared;
    if (node->hasPayload()) {
      EXPECT_TRUE(tree.isNodeOccupied(node));
      EXPECT_GT(node->getPointCount(), 0.0f);
      ++labelled;
    }
  }
  EXPECT_GT(compared, 10000u);
  EXPECT_GT(labelled, 1000u);
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    const auto* ref = reference.search(it.getKey(), static_cast<unsigned>(it.getDepth()));
    ASSERT_NE(ref, nullptr);
    ASSERT_EQ(ref->getLogOdds(), it->getLogOdds());
  }
}

}  // namespace
}  // namespace cndt
