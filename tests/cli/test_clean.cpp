// `cndt clean`: the map built as `cndt map` builds it, every input point
// kept or removed by that final map, kept + removed = the input point for
// point; --map; bad command lines and inputs.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <tuple>

#include "CliTestSupport.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/io/PointCloudPcd.h"
#include "cndt_octomap/io/Scan.h"

namespace cndt::test {
namespace {

using Point = std::tuple<float, float, float, uint32_t>;

std::vector<Point> pointsOf(const io::PointCloudData& c) {
  std::vector<Point> out;
  for (size_t i = 0; i < c.points.size(); ++i)
    out.emplace_back(c.points[i].x(), c.points[i].y(), c.points[i].z(), c.labels.empty() ? 0u : c.labels[i]);
  return out;
}

// A real labelled scan with a moving car (SemanticKITTI 07/000964) and the
// first labelled frame of 00, each in its own sensor frame.
TEST(CliClean, KeptPlusRemovedIsTheInputPointForPoint) {
  TempDir dir;
  const std::string out = dir.file("static.pcd"), dyn = dir.file("dynamic.pcd"), ot = dir.file("map.ot");
  // Two scans of different places, each at the identity: registering one
  // against the other means nothing, so refinement is off here; the gate is
  // off so that the decision is the cell's occupancy alone (checked below).
  const RunResult r = runCndt({"clean", kitti07(), kitti00(), "--frames", "0:0", "--pose", "identity", "-o", out,
                               "--dynamic", dyn, "--save-map", ot, "--threads", "2", "--no-refine-poses",
                               "--gaussian-gate", "0"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(fieldOf(r.out, "kept").find("static.pcd"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("cndt clean:"), std::string::npos) << r.err;  // progress like cndt map

  const io::PointCloudData kept = io::readPointCloudPcd(out), removed = io::readPointCloudPcd(dyn);
  ASSERT_EQ(kept.labels.size(), kept.points.size());  // labelled input: labelled output
  std::vector<Point> split = pointsOf(kept), input;
  const auto rest = pointsOf(removed);
  split.insert(split.end(), rest.begin(), rest.end());
  io::SourceOptions identity;
  identity.pose = io::SourceOptions::Pose::Identity;
  for (const std::string& seq : {kitti07(), kitti00()}) {
    const auto source = io::openScanSource(seq, identity);
    for (size_t i = 0; i < 1; ++i) {
      const io::Scan s = source->read(i);
      for (size_t k = 0; k < s.points.size(); ++k)
        input.emplace_back(s.points[k].x(), s.points[k].y(), s.points[k].z(), s.labels[k]);
    }
  }
  EXPECT_GT(input.size(), 240000u);
  EXPECT_GT(kept.points.size(), input.size() / 2);
  EXPECT_GT(removed.points.size(), 1000u);
  std::sort(split.begin(), split.end());
  std::sort(input.begin(), input.end());
  EXPECT_TRUE(split == input) << split.size() << " points written, " << input.size() << " read";

  // The decision is the final map's: kept points lie in occupied cells, removed ones do not.
  const auto map = readClusteredNdtOcTree(ot);
  EXPECT_EQ(map->scanCount(), 2u);
  for (size_t i = 0; i < kept.points.size(); i += 97) {
    const auto* node = map->search(kept.points[i]);
    ASSERT_TRUE(node && map->isNodeOccupied(node)) << i;
  }
  for (size_t i = 0; i < removed.points.size(); i += 97) {
    const auto* node = map->search(removed.points[i]);
    ASSERT_FALSE(node && map->isNodeOccupied(node)) << i;
  }

  // The same map given with --map classifies the same way, byte for byte.
  const std::string again = dir.file("again.pcd");
  const RunResult m = runCndt({"clean", kitti07(), kitti00(), "--frames", "0:0", "--pose", "identity", "--map", ot,
                               "-o", again, "-q", "--gaussian-gate", "0"});
  ASSERT_EQ(m.exit_code, 0) << describe(m);
  EXPECT_TRUE(m.out.empty()) << m.out;
  EXPECT_EQ(readFile(again), readFile(out));

  // --gaussian-gate only ever removes more.
  const std::string gated = dir.file("gated.pcd");
  const RunResult g = runCndt({"clean", kitti07(), kitti00(), "--frames", "0:0", "--pose", "identity", "--map", ot,
                               "-o", gated, "-q", "--gaussian-gate", "3"});
  ASSERT_EQ(g.exit_code, 0) << describe(g);
  const size_t gated_points = io::readPointCloudPcd(gated).points.size();
  EXPECT_LT(gated_points, kept.points.size());
  EXPECT_GT(gated_points, kept.points.size() / 2);
}

// By default the map is built with the cleaning settings and each scan is
// registered against it: still every input point comes out, kept or removed,
// as it came in.
TEST(CliClean, TheCleaningDefaultsRefineAndKeepEveryPointAsItCameIn) {
  TempDir dir;
  const std::string out = dir.file("static.pcd"), dyn = dir.file("dynamic.pcd"), ot = dir.file("map.ot");
  const std::string drive = dataPath("kitti-raw-0005/sequences/00");
  const RunResult r = runCndt({"clean", drive, "--frames", "0:2", "-r", "0.6", "-o", out, "--dynamic", dyn,
                               "--save-map", ot});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const auto map = readClusteredNdtOcTree(ot);
  EXPECT_DOUBLE_EQ(map->getSensorModel().prob_miss, NdtSensorModel::cleaning().prob_miss);
  const io::PointCloudData kept = io::readPointCloudPcd(out), removed = io::readPointCloudPcd(dyn);
  std::vector<Point> split = pointsOf(kept), input;
  const auto rest = pointsOf(removed);
  split.insert(split.end(), rest.begin(), rest.end());
  const auto source = io::openScanSource(drive);
  for (size_t i = 0; i <= 2; ++i) {
    const io::Scan s = source->read(i);
    for (size_t k = 0; k < s.points.size(); ++k)
      input.emplace_back(s.points[k].x(), s.points[k].y(), s.points[k].z(), s.labels[k]);
  }
  std::sort(split.begin(), split.end());
  std::sort(input.begin(), input.end());
  EXPECT_TRUE(split == input) << split.size() << " points written, " << input.size() << " read";
  EXPECT_GT(kept.points.size(), input.size() / 2);
  // --map-defaults: cndt map's settings.
  const RunResult plain =
      runCndt({"clean", drive, "--frames", "0:0", "--map-defaults", "-o", out, "--save-map", ot, "-q"});
  ASSERT_EQ(plain.exit_code, 0) << describe(plain);
  EXPECT_DOUBLE_EQ(readClusteredNdtOcTree(ot)->getResolution(), 0.6);
  EXPECT_DOUBLE_EQ(readClusteredNdtOcTree(ot)->getSensorModel().prob_miss, NdtSensorModel::kitti().prob_miss);
}

TEST(CliClean, BadCommandLinesAndInputs) {
  TempDir dir;
  const std::string out = dir.file("out.pcd");
  RunResult r = runCndt({"clean", kitti07(), "--pose", "identity", "-o", dir.file("out.ply")});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find(".pcd"), std::string::npos) << r.err;
  r = runCndt({"clean", kitti07(), "--pose", "identity", "-o", out, "--dynamic", out});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  r = runCndt({"clean", kitti07(), "--pose", "identity", "-o", out, "--map", dir.file("none.ot"), "--mode", "octomap"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find("do not apply"), std::string::npos) << r.err;
  r = runCndt({"clean", kitti07(), "--pose", "identity", "-o", out, "--map", dir.file("none.ot")});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find("none.ot"), std::string::npos) << r.err;
  r = runCndt({"clean", dir.file("missing"), "-o", out});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find("missing: does not exist"), std::string::npos) << r.err;
  r = runCndt({"clean", kitti07(), "-o", out});  // no poses.txt: the hint of cndt map
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find("--pose identity"), std::string::npos) << r.err;
  r = runCndt({"clean", kitti07(), "--pose", "identity", "-o", dir.file("no/such/folder/out.pcd")});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_EQ(filesIn(dir.path().string()), std::vector<std::string>{});  // nothing written on any error
}

}  // namespace
}  // namespace cndt::test
