#include <gtest/gtest.h>
#include <octomap/math/Pose6D.h>

#include <cmath>
#include <cstdio>

#include "IoTestSupport.h"
#include "TempDir.h"
#include "cndt_octomap/io/Log2GraphSource.h"
#include "cndt_octomap/io/Scan.h"
#include "cndt_octomap/io/ScanGraphSource.h"

namespace cndt::io {
namespace {

using test::throwsInputError;

const char* const kLog =
    "# a log2graph log\n"
    "\n"
    "NODE 1 2 3 0.1 -0.2 0.7\n"
    "1 0 0\n"
    "0 2 0   # a comment after a point\n"
    "   \n"
    "0 0 3\r\n"
    "NODE -4 0.5 0 0 0 -1.5707963267948966\n"
    "# the second scan\n"
    "10 0 0\n"
    "nan 1 1\n"
    "5 5 5\n";

void expectNear(const octomap::point3d& a, const octomap::point3d& b) {
  EXPECT_NEAR((a - b).norm(), 0.0, 1e-5) << a << " vs " << b;
}

TEST(Log2GraphSource, ReadsNodesAndPointsAsOctomapPoses) {
  test::TempDir dir;
  const auto path = dir.file("scans.log");
  test::writeFile(path, kLog);
  Log2GraphSource source(path);
  ASSERT_EQ(source.size(), 2u);

  // Reference: OctoMap's own pose6d built from the same six numbers.
  const octomath::Pose6D first(1, 2, 3, 0.1, -0.2, 0.7);
  const Scan a = source.read(0);
  ASSERT_EQ(a.points.size(), 3u);
  expectNear(a.points[0], first.transform(octomap::point3d(1, 0, 0)));
  expectNear(a.points[1], first.transform(octomap::point3d(0, 2, 0)));
  expectNear(a.points[2], first.transform(octomap::point3d(0, 0, 3)));
  EXPECT_EQ(a.origin, octomap::point3d(1, 2, 3));

  const Scan b = source.read(1);
  EXPECT_EQ(b.index, 1u);
  EXPECT_EQ(b.skipped_nonfinite, 1u);
  ASSERT_EQ(b.points.size(), 2u);
  expectNear(b.points[0], octomap::point3d(-4, 0.5f - 10, 0));  // yaw -90 degrees: +x becomes -y
  expectNear(b.points[1], octomath::Pose6D(-4, 0.5, 0, 0, 0, -1.5707963267948966).transform(octomap::point3d(5, 5, 5)));
}

TEST(Log2GraphSource, IdentityPosesKeepSensorFramePoints) {
  test::TempDir dir;
  test::writeFile(dir.file("a.log"), kLog);
  SourceOptions o;
  o.pose = SourceOptions::Pose::Identity;
  const Scan scan = Log2GraphSource(dir.file("a.log"), o).read(0);
  EXPECT_EQ(scan.points[1], octomap::point3d(0, 2, 0));
  EXPECT_EQ(scan.origin, octomap::point3d(0, 0, 0));
}

// The real ScanGraph written out as a log2graph log must read back the same.
TEST(Log2GraphSource, RealSphericalScanAsLogMatchesTheGraph) {
  SourceOptions identity;
  identity.pose = SourceOptions::Pose::Identity;
  const Scan node_frame = ScanGraphSource(test::dataPath("octomap/spherical_scan.graph"), identity).read(0);
  std::string log = "NODE 1 0 -0.5 0 0 0\n";
  char line[128];
  for (const auto& p : node_frame.points) {
    std::snprintf(line, sizeof(line), "%.17g %.17g %.17g\n", double{p.x()}, double{p.y()}, double{p.z()});
    log += line;
  }
  test::TempDir dir;
  test::writeFile(dir.file("sphere.txt"), log);
  const auto source = openScanSource(dir.file("sphere.txt"));  // .txt, but its first line is NODE
  ASSERT_NE(dynamic_cast<Log2GraphSource*>(source.get()), nullptr);
  const Scan from_log = source->read(0);
  const Scan from_graph = ScanGraphSource(test::dataPath("octomap/spherical_scan.graph")).read(0);
  ASSERT_EQ(from_log.points.size(), 10201u);
  for (size_t k = 0; k < from_log.points.size(); ++k) EXPECT_EQ(from_log.points[k], from_graph.points[k]) << k;
}

TEST(Log2GraphSource, MalformedPointLineNamesItsLine) {
  test::TempDir dir;
  const auto path = dir.file("bad.log");
  test::writeFile(path, "NODE 0 0 0 0 0 0\n1 2 3\n4 5\n");
  EXPECT_TRUE(throwsInputError([&] { Log2GraphSource s(path); }, path, "line 3: expected a point"));
  test::writeFile(path, "NODE 0 0 0 0 0 0\n1 2 3\n# fine\n4 five 6\n");
  EXPECT_TRUE(throwsInputError([&] { Log2GraphSource s(path); }, path, "line 4: value \"five\" is not a number"));
}

TEST(Log2GraphSource, MalformedNodeLine) {
  test::TempDir dir;
  const auto path = dir.file("bad.log");
  test::writeFile(path, "NODE 0 0 0 0 0 0\n1 2 3\nNODE 1 2 3 0 0\n");
  EXPECT_TRUE(throwsInputError([&] { Log2GraphSource s(path); }, path, "line 3: NODE expects x y z roll pitch yaw"));
  test::writeFile(path, "NODE 0 0 inf 0 0 0\n1 2 3\n");
  EXPECT_TRUE(throwsInputError([&] { Log2GraphSource s(path); }, path, "line 1: NODE value \"inf\""));
}

TEST(Log2GraphSource, PointBeforeFirstNodeAndNoNodes) {
  test::TempDir dir;
  const auto path = dir.file("bad.log");
  test::writeFile(path, "# header\n1 2 3\nNODE 0 0 0 0 0 0\n");
  EXPECT_TRUE(throwsInputError([&] { Log2GraphSource s(path); }, path, "line 2: a point before the first NODE"));
  test::writeFile(path, "# only comments\n\n");
  EXPECT_TRUE(throwsInputError([&] { Log2GraphSource s(path); }, path, "contains no NODE line"));
}

TEST(Log2GraphSource, NodeWithoutPoints) {
  test::TempDir dir;
  const auto path = dir.file("a.log");
  test::writeFile(path, "NODE 0 0 0 0 0 0\nNODE 1 0 0 0 0 0\n1 2 3\n");
  Log2GraphSource source(path);
  ASSERT_EQ(source.size(), 2u);
  EXPECT_TRUE(throwsInputError([&] { source.read(0); }, path, "scan 0 (NODE at line 1) contains no points"));
  EXPECT_EQ(source.read(1).points.size(), 1u);
}

TEST(Log2GraphSource, Detection) {
  test::TempDir dir;
  test::writeFile(dir.file("a.log"), "# c\n\nNODE 0 0 0 0 0 0\n1 2 3\n");
  test::writeFile(dir.file("b.log"), "1 2 3\n");
  EXPECT_TRUE(looksLikeLog2Graph(dir.file("a.log")));
  EXPECT_FALSE(looksLikeLog2Graph(dir.file("b.log")));
  EXPECT_FALSE(looksLikeLog2Graph(dir.file("missing.log")));
  const auto source = openScanSource(dir.file("a.log"));
  EXPECT_EQ(source->describe().rfind("log2graph log", 0), 0u) << source->describe();
}

}  // namespace
}  // namespace cndt::io
