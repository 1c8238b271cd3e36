#include <gtest/gtest.h>
#include <octomap/ScanGraph.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "IoTestSupport.h"
#include "TempDir.h"
#include "cndt_octomap/io/Scan.h"
#include "cndt_octomap/io/ScanGraphSource.h"

namespace cndt::io {
namespace {

namespace fs = std::filesystem;
using test::appendRaw;
using test::throwsInputError;

const std::string kSpherical = test::dataPath("octomap/spherical_scan.graph");

// A graph written by OctoMap itself: two nodes with rotated poses, one edge.
std::string writeOctomapGraph(const std::string& path) {
  octomap::ScanGraph graph;
  auto* a = new octomap::Pointcloud();
  a->push_back(1, 2, 3);
  a->push_back(-4, 0.5f, 2);
  auto* b = new octomap::Pointcloud();
  for (int i = 0; i < 5; ++i) b->push_back(0.5f * i, -1.0f * i, 2.0f);
  auto* na = graph.addNode(a, octomap::pose6d(1, 2, 3, 0.1, 0.2, 0.3));
  auto* nb = graph.addNode(b, octomap::pose6d(-5, 0, 1.5, 0, 0, 1.2));
  graph.addEdge(na, nb, octomap::pose6d(0.5, 0, 0, 0, 0, 0));
  EXPECT_TRUE(graph.writeBinary(path));
  return path;
}

// Our reading of every node agrees with OctoMap's ScanGraph::readBinary.
void expectAgreesWithOctomap(const std::string& path) {
  octomap::ScanGraph reference;
  ASSERT_TRUE(reference.readBinary(path));
  ScanGraphSource source(path);
  ASSERT_EQ(source.size(), reference.size());
  size_t i = 0;
  for (auto it = reference.begin(); it != reference.end(); ++it, ++i) {
    const octomap::ScanNode& node = **it;
    const Scan scan = source.read(i);
    EXPECT_EQ(source.nodeId(i), node.id);
    ASSERT_EQ(scan.points.size(), node.scan->size());
    EXPECT_NEAR((scan.origin - node.pose.trans()).norm(), 0.0, 1e-6);
    for (size_t k = 0; k < scan.points.size(); ++k) {
      const octomap::point3d expected = node.pose.transform((*node.scan)[k]);
      EXPECT_NEAR((scan.points[k] - expected).norm(), 0.0, 1e-5) << "node " << i << " point " << k;
    }
  }
}

TEST(ScanGraphSource, ReadsRealSphericalScan) {
  ScanGraphSource source(kSpherical);
  ASSERT_EQ(source.size(), 1u);
  EXPECT_EQ(source.edgeCount(), 0u);
  EXPECT_FALSE(source.hasLabels());
  const Scan scan = source.read(0);
  ASSERT_EQ(scan.points.size(), 10201u);
  EXPECT_EQ(scan.origin, octomap::point3d(1, 0, -0.5f));
  EXPECT_TRUE(scan.T_world_sensor.linear().isIdentity());
  // Stored in the node frame; in the world it is shifted by the node pose.
  EXPECT_NEAR(scan.points[0].x(), 1 + 3.2941854000091553, 1e-6);
  EXPECT_NEAR(scan.points[0].y(), -1.525070071220398, 1e-6);
  EXPECT_NEAR(scan.points[0].z(), -0.5 + 1.703762412071228, 1e-6);
  for (const auto& p : scan.points) EXPECT_NEAR((p - scan.origin).norm(), 4.01, 1e-4);
}

TEST(ScanGraphSource, RealFileAgreesWithOctomapReader) { expectAgreesWithOctomap(kSpherical); }

TEST(ScanGraphSource, OctomapWrittenGraphWithRotationsAndEdges) {
  test::TempDir dir;
  const auto path = writeOctomapGraph(dir.file("two.graph"));
  ScanGraphSource source(path);
  EXPECT_EQ(source.size(), 2u);
  EXPECT_EQ(source.edgeCount(), 1u);
  EXPECT_NE(source.describe().find("7 points"), std::string::npos) << source.describe();
  expectAgreesWithOctomap(path);
}

TEST(ScanGraphSource, IdentityPosesKeepNodeFramePoints) {
  SourceOptions o;
  o.pose = SourceOptions::Pose::Identity;
  const Scan scan = ScanGraphSource(kSpherical, o).read(0);
  EXPECT_EQ(scan.origin, octomap::point3d(0, 0, 0));
  EXPECT_EQ(scan.points[0], octomap::point3d(3.2941854000091553f, -1.525070071220398f, 1.703762412071228f));
}

// Every prefix of a valid graph is truncated somewhere: each must be an
// InputError naming the file, never a crash or a silent short read.
TEST(ScanGraphSource, EveryTruncationIsAnInputError) {
  test::TempDir dir;
  const std::string full = test::readFile(writeOctomapGraph(dir.file("full.graph")));
  const auto cut = dir.file("cut.graph");
  for (size_t n = 0; n < full.size(); ++n) {
    test::writeFile(cut, full.substr(0, n));
    EXPECT_TRUE(throwsInputError([&] { ScanGraphSource s(cut); }, cut, "")) << "prefix of " << n << " bytes";
  }
}

TEST(ScanGraphSource, TruncatedRealFile) {
  test::TempDir dir;
  const auto cut = dir.file("spherical.graph");
  test::copyPrefix(kSpherical, cut, fs::file_size(kSpherical) / 2);
  EXPECT_TRUE(throwsInputError([&] { ScanGraphSource s(cut); }, cut, "truncated: node 0 declares 10201 points"));
  test::copyPrefix(kSpherical, cut, fs::file_size(kSpherical) - 4);
  EXPECT_TRUE(throwsInputError([&] { ScanGraphSource s(cut); }, cut, "the edge count"));
}

TEST(ScanGraphSource, HugeCountsAreRefusedBeforeAllocating) {
  test::TempDir dir;
  const auto path = dir.file("huge.graph");
  std::string bytes;
  appendRaw(bytes, uint32_t{0xFFFFFFFFu});
  bytes += std::string(200, '\0');
  test::writeFile(path, bytes);
  EXPECT_TRUE(throwsInputError([&] { ScanGraphSource s(path); }, path, "4294967295 nodes need at least"));

  std::string real = test::readFile(kSpherical);
  const uint32_t many = 0x7FFFFFFF;
  std::memcpy(&real[4], &many, 4);
  test::writeFile(path, real);
  EXPECT_TRUE(throwsInputError([&] { ScanGraphSource s(path); }, path, "declares 2147483647 points"));
}

TEST(ScanGraphSource, BadMarkersTrailingBytesAndNoNodes) {
  test::TempDir dir;
  const auto path = dir.file("bad.graph");
  std::string real = test::readFile(kSpherical);
  const size_t pose_at = real.size() - 72;  // translation marker of the node pose
  std::string bad = real;
  bad[pose_at] = 9;
  test::writeFile(path, bad);
  EXPECT_TRUE(throwsInputError([&] { ScanGraphSource s(path); }, path, "translation should start with 3"));

  bad = real;
  bad[8] = 7;  // marker of the first point
  test::writeFile(path, bad);
  ScanGraphSource opened(path);  // points are checked when read
  EXPECT_TRUE(throwsInputError([&] { opened.read(0); }, path, "point 0 of node 0 should start with 3"));

  test::writeFile(path, real + "extra");
  EXPECT_TRUE(throwsInputError([&] { ScanGraphSource s(path); }, path, "5 unexpected bytes"));

  std::string empty;
  appendRaw(empty, uint32_t{0});
  appendRaw(empty, uint32_t{0});
  test::writeFile(path, empty);
  EXPECT_TRUE(throwsInputError([&] { ScanGraphSource s(path); }, path, "0 nodes"));

  bad = real;
  const double zero = 0.0;
  std::memcpy(&bad[pose_at + 28 + 4], &zero, 8);  // w of the rotation
  test::writeFile(path, bad);
  EXPECT_TRUE(throwsInputError([&] { ScanGraphSource s(path); }, path, "not a unit quaternion"));
}

TEST(ScanGraphSource, NodeWithoutPoints) {
  test::TempDir dir;
  const auto path = dir.file("empty-node.graph");
  octomap::ScanGraph graph;
  graph.addNode(new octomap::Pointcloud(), octomap::pose6d(0, 0, 0, 0, 0, 0));
  ASSERT_TRUE(graph.writeBinary(path));
  ScanGraphSource source(path);
  ASSERT_EQ(source.size(), 1u);
  EXPECT_TRUE(throwsInputError([&] { source.read(0); }, path, "node 0 contains no points"));
}

TEST(ScanGraphSource, MissingFile) {
  test::TempDir dir;
  EXPECT_TRUE(throwsInputError([&] { ScanGraphSource s(dir.file("x.graph")); }, "x.graph", "does not exist"));
}

}  // namespace
}  // namespace cndt::io
