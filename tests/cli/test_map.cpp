// `cndt map` on every kind of real input in ../shared/data, and its options.

#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "CliTestSupport.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/SemanticKittiLabels.h"
#include "cndt_octomap/io/Scan.h"

namespace cndt::test {
namespace {

struct MappedInput {
  RunResult run;
  std::unique_ptr<ClusteredNdtOcTree> map;
};

MappedInput mapInput(const TempDir& dir, std::vector<std::string> args, const std::string& name = "map.ot") {
  MappedInput m;
  args.insert(args.begin(), "map");
  args.push_back("-o");
  args.push_back(dir.file(name));
  m.run = runCndt(args);
  if (m.run.exit_code == 0) m.map = readClusteredNdtOcTree(dir.file(name));
  return m;
}

size_t occupiedCellsOfClass(const ClusteredNdtOcTree& map, uint16_t class_id) {
  size_t n = 0;
  for (auto it = map.begin_leafs(), end = map.end_leafs(); it != end; ++it)
    if (map.isNodeOccupied(*it) && it->getLabel() == class_id) ++n;
  return n;
}

TEST(CliMap, KittiSequenceWithLabelsAndIdentityPoses) {
  TempDir dir;
  const auto m = mapInput(dir, {kitti00(), "--pose", "identity", "--frames", "0:2"});
  ASSERT_EQ(m.run.exit_code, 0) << describe(m.run);
  EXPECT_EQ(m.map->scanCount(), 3u);
  EXPECT_EQ(m.map->getUpdateMode(), UpdateMode::ClusteredNdtOm);
  EXPECT_DOUBLE_EQ(m.map->getResolution(), 0.6);
  EXPECT_GT(occupiedCellsOfClass(*m.map, 40), 100u) << "road cells";  // labels made it into the map
  EXPECT_GT(m.map->clusters().count(), 0u);
  // The summary names what the map holds.
  EXPECT_EQ(fieldOf(m.run.out, "scans").rfind("3 inserted from 1 input", 0), 0u) << m.run.out;
  EXPECT_NE(fieldOf(m.run.out, "clusters").find(std::to_string(m.map->clusters().count()) + " (largest " +
                                                std::to_string(m.map->clusters().largestClusterSize())),
            std::string::npos)
      << m.run.out;
  // (The live tree's memoryUsage, which a reloaded copy need not match
  // byte for byte: index capacities depend on the map's history.)
  EXPECT_NE(fieldOf(m.run.out, "memory").find(" bytes)"), std::string::npos) << m.run.out;
  EXPECT_NE(fieldOf(m.run.out, "cells").find(std::to_string(m.map->size()) + " nodes"), std::string::npos);
  EXPECT_NE(fieldOf(m.run.out, "time").find("scans/s"), std::string::npos);
}

TEST(CliMap, KittiScanWithAMovingCar) {
  TempDir dir;
  const auto m = mapInput(dir, {kitti07(), "--pose", "identity"});
  ASSERT_EQ(m.run.exit_code, 0) << describe(m.run);
  EXPECT_EQ(m.map->scanCount(), 1u);
  EXPECT_GT(occupiedCellsOfClass(*m.map, 252), 0u) << "moving-car cells";
  // Every point of the scan is accounted for.
  EXPECT_EQ(fieldOf(m.run.out, "points").rfind("120485 read", 0), 0u) << m.run.out;
}

TEST(CliMap, TinySemanticKittiSet) {
  TempDir dir;
  const auto m = mapInput(dir, {kittiTiny(), "--pose", "identity", "--min-range", "0"});
  ASSERT_EQ(m.run.exit_code, 0) << describe(m.run);
  EXPECT_EQ(m.map->scanCount(), 1u);
  EXPECT_EQ(fieldOf(m.run.out, "points").rfind("50 read, 50 used", 0), 0u) << m.run.out;
}

TEST(CliMap, PcdFolder) {
  TempDir dir;
  const auto m = mapInput(dir, {dataPath("pcd")});
  ASSERT_EQ(m.run.exit_code, 0) << describe(m.run);
  EXPECT_EQ(m.map->scanCount(), 2u);
  EXPECT_GT(m.map->getNumLeafNodes(), 1000u);
}

TEST(CliMap, CompressedXyzScan) {
  TempDir dir;
  const auto m = mapInput(dir, {dataPath("octomap/scan.dat.bz2"), "--mode", "ndt-om"});
  ASSERT_EQ(m.run.exit_code, 0) << describe(m.run);
  EXPECT_EQ(m.map->scanCount(), 1u);
  EXPECT_EQ(m.map->getUpdateMode(), UpdateMode::NdtOm);
  EXPECT_EQ(fieldOf(m.run.out, "points").rfind("88206 read", 0), 0u) << m.run.out;
}

TEST(CliMap, ScanGraph) {
  TempDir dir;
  const auto m = mapInput(dir, {dataPath("octomap/spherical_scan.graph"), "--mode", "octomap"});
  ASSERT_EQ(m.run.exit_code, 0) << describe(m.run);
  EXPECT_EQ(m.map->scanCount(), 1u);
  EXPECT_EQ(m.map->getUpdateMode(), UpdateMode::OctoMap);
  EXPECT_GT(m.map->getNumLeafNodes(), 50u);
}

TEST(CliMap, SeveralInputsAreInsertedInOrder) {
  TempDir dir;
  const auto both = mapInput(dir, {kittiTiny(), kitti07(), "--pose", "identity"}, "both.ot");
  ASSERT_EQ(both.run.exit_code, 0) << describe(both.run);
  EXPECT_EQ(both.map->scanCount(), 2u);
  EXPECT_EQ(fieldOf(both.run.out, "scans").rfind("2 inserted from 2 inputs", 0), 0u) << both.run.out;
  // The same as mapping the first, then continuing with the second.
  const auto first = mapInput(dir, {kittiTiny(), "--pose", "identity"}, "first.ot");
  ASSERT_EQ(first.run.exit_code, 0) << describe(first.run);
  const auto second = mapInput(dir, {kitti07(), "--pose", "identity", "--update", dir.file("first.ot")}, "second.ot");
  ASSERT_EQ(second.run.exit_code, 0) << describe(second.run);
  EXPECT_TRUE(*both.map == *second.map);
}

TEST(CliMap, FramesWithAStep) {
  TempDir dir;
  const auto m = mapInput(dir, {kitti00(), "--pose", "identity", "--frames", "1:5:2", "--mode", "octomap"});
  ASSERT_EQ(m.run.exit_code, 0) << describe(m.run);
  EXPECT_EQ(m.map->scanCount(), 3u);  // positions 1, 3, 5
}

// --min-range and --max-range mean the same in every mode: OctoMap's own
// update knows only a maximum range, so the tree drops the near points first.
TEST(CliMap, RangeLimitsCountTheSameInEveryMode) {
  TempDir dir;
  std::string points_line[2];
  const char* modes[2] = {"octomap", "ndt-om"};
  for (int i = 0; i < 2; ++i) {
    const auto m = mapInput(dir, {kitti07(), "--pose", "identity", "--mode", modes[i], "--min-range", "5",
                                  "--max-range", "20"},
                            std::string(modes[i]) + ".ot");
    ASSERT_EQ(m.run.exit_code, 0) << describe(m.run);
    points_line[i] = fieldOf(m.run.out, "points");
    size_t read = 0, used = 0, skipped = 0;
    ASSERT_EQ(std::sscanf(points_line[i].c_str(), "%zu read, %zu used, %zu skipped", &read, &used, &skipped), 3)
        << points_line[i];
    EXPECT_EQ(read, 120485u);
    EXPECT_EQ(read, used + skipped);
    EXPECT_GT(skipped, 10000u) << "most of the scan lies beyond 20 m or within 5 m";
  }
  EXPECT_EQ(points_line[0], points_line[1]);
}

TEST(CliMap, NoLabels) {
  TempDir dir;
  const auto m = mapInput(dir, {kitti07(), "--pose", "identity", "--no-labels"});
  ASSERT_EQ(m.run.exit_code, 0) << describe(m.run);
  for (auto it = m.map->begin_leafs(), end = m.map->end_leafs(); it != end; ++it) ASSERT_EQ(it->getLabel(), 0u);
  EXPECT_EQ(m.map->clusters().count(), 0u);
}

TEST(CliMap, ModesAndSettingsAreSaved) {
  TempDir dir;
  const auto m = mapInput(dir, {kittiTiny(), "--pose", "identity", "--mode", "ndt-om", "--resolution", "0.4",
                                "--eta", "0.3", "--clamp-min", "-40", "--min-range", "1", "--max-range", "50",
                                "--no-clustering", "--membership-test", "pearson", "--w-cluster", "0.5",
                                "--instance-aware", "--decisive-by-likelihood", "--no-scan-gaussian"});
  ASSERT_EQ(m.run.exit_code, 0) << describe(m.run);
  EXPECT_EQ(m.map->getUpdateMode(), UpdateMode::NdtOm);
  EXPECT_DOUBLE_EQ(m.map->getResolution(), 0.4);
  const NdtSensorModel& s = m.map->getSensorModel();
  EXPECT_DOUBLE_EQ(s.eta, 0.3);
  EXPECT_DOUBLE_EQ(s.clamp_min_log_odds, -40.0);
  EXPECT_DOUBLE_EQ(s.min_range_m, 1.0);
  EXPECT_DOUBLE_EQ(s.max_range_m, 50.0);
  EXPECT_FALSE(s.decisive_needs_free_evidence);
  EXPECT_FALSE(s.judge_new_cells_by_scan_gaussian);
  const ClusteringSettings& c = m.map->getClusteringSettings();
  EXPECT_FALSE(c.enabled);
  EXPECT_TRUE(c.instance_aware);
  EXPECT_EQ(c.membership_test, MembershipTest::PearsonPValue);
  EXPECT_DOUBLE_EQ(c.w_cluster, 0.5);
  // clustering options in a mode without clusters: said, not refused
  EXPECT_NE(m.run.err.find("no effect in ndt-om mode"), std::string::npos) << m.run.err;
}

TEST(CliMap, PaperPresetAndClusterClasses) {
  TempDir dir;
  const auto m = mapInput(dir, {kittiTiny(), "--pose", "identity", "--paper", "--cluster-classes", "car,252,person"});
  ASSERT_EQ(m.run.exit_code, 0) << describe(m.run);
  EXPECT_DOUBLE_EQ(m.map->getSensorModel().clamp_min_log_odds, NdtSensorModel::paper().clamp_min_log_odds);
  EXPECT_EQ(m.map->getSensorModel().decisive_needs_free_evidence, NdtSensorModel::paper().decisive_needs_free_evidence);
  EXPECT_EQ(m.map->getClusteringSettings().clusterable_classes, (std::vector<uint16_t>{10, 252, 30}));
  const auto bad = mapInput(dir, {kittiTiny(), "--pose", "identity", "--cluster-classes", "car,nonsense"}, "bad.ot");
  EXPECT_EQ(bad.run.exit_code, 2) << describe(bad.run);
  EXPECT_NE(bad.run.err.find("nonsense"), std::string::npos) << bad.run.err;
}

inline std::string kittiRaw() { return dataPath("kitti-raw-0005/sequences/00"); }

// The lines of a TUM trajectory that are poses (not comments), split in fields.
std::vector<std::vector<double>> tumLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<double>> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::vector<double> v;
    for (double x; fields >> x;) v.push_back(x);
    out.push_back(v);
  }
  return out;
}

TEST(CliMap, CleaningRefinesPosesAndWritesTheTrajectory) {
  TempDir dir;
  const std::string trajectory = dir.file("refined.txt");
  const auto m = mapInput(dir, {kittiRaw(), "--frames", "0:4", "--cleaning", "-r", "0.6", "--trajectory", trajectory,
                                "--threads", "2"});
  ASSERT_EQ(m.run.exit_code, 0) << describe(m.run);
  // The cleaning sensor model, the resolution given.
  EXPECT_DOUBLE_EQ(m.map->getResolution(), 0.6);
  EXPECT_DOUBLE_EQ(m.map->getSensorModel().prob_miss, NdtSensorModel::cleaning().prob_miss);
  EXPECT_DOUBLE_EQ(m.map->getSensorModel().clamp_min_log_odds, NdtSensorModel::cleaning().clamp_min_log_odds);
  // Every scan after the first registered against the map.
  EXPECT_NE(fieldOf(m.run.out, "poses").find("4 registered, 0 kept"), std::string::npos) << m.run.out;
  const auto poses = tumLines(trajectory);
  ASSERT_EQ(poses.size(), 5u);
  for (size_t i = 0; i < poses.size(); ++i) {
    ASSERT_EQ(poses[i].size(), 8u);
    EXPECT_EQ(poses[i][0], static_cast<double>(i));  // frame index as time stamp
  }
  // The first scan has nothing to match: its pose stays as given (identity).
  for (int k = 1; k <= 3; ++k) EXPECT_EQ(poses[0][k], 0.0);
  // Later ones moved by centimetres: the car drives about 0.4 m a scan.
  EXPECT_GT(poses[4][1], 1.0);

  // Without --cleaning nothing is refined; --refine-poses alone refines.
  const auto plain = mapInput(dir, {kittiRaw(), "--frames", "0:1", "-r", "0.6"}, "plain.ot");
  ASSERT_EQ(plain.run.exit_code, 0) << describe(plain.run);
  EXPECT_EQ(fieldOf(plain.run.out, "poses"), "") << plain.run.out;
  EXPECT_DOUBLE_EQ(plain.map->getSensorModel().prob_miss, NdtSensorModel::kitti().prob_miss);
  const auto refined = mapInput(dir, {kittiRaw(), "--frames", "0:1", "-r", "0.6", "--refine-poses"}, "r.ot");
  ASSERT_EQ(refined.run.exit_code, 0) << describe(refined.run);
  EXPECT_NE(fieldOf(refined.run.out, "poses").find("1 registered"), std::string::npos) << refined.run.out;
  // --cleaning picks 0.2 m unless -r is given; --no-refine-poses wins.
  const auto fine = mapInput(dir, {kittiRaw(), "--frames", "0:0", "--cleaning", "--no-refine-poses"}, "fine.ot");
  ASSERT_EQ(fine.run.exit_code, 0) << describe(fine.run);
  EXPECT_DOUBLE_EQ(fine.map->getResolution(), 0.2);
  EXPECT_EQ(fieldOf(fine.run.out, "poses"), "") << fine.run.out;
}

TEST(CliMap, ThreadCountDoesNotChangeTheMap) {
  TempDir dir;
  const auto one = mapInput(dir, {kitti07(), "--pose", "identity", "--threads", "1"}, "one.ot");
  const auto two = mapInput(dir, {kitti07(), "--pose", "identity", "--threads", "2"}, "two.ot");
  ASSERT_EQ(one.run.exit_code, 0) << describe(one.run);
  ASSERT_EQ(two.run.exit_code, 0) << describe(two.run);
  EXPECT_EQ(readFile(dir.file("one.ot")), readFile(dir.file("two.ot")));
}

// The tree applies the range limits itself: a library user with cndt map's
// settings (NdtSensorModel::kitti()) gets cndt map's map, byte for byte.
TEST(CliMap, TheLibraryWithTheSameSettingsMakesTheSameMap) {
  TempDir dir;
  for (const char* mode : {"octomap", "ndt-om", "c-ndt-om"}) {
    SCOPED_TRACE(mode);
    const std::string name = std::string(mode) + ".ot";
    const auto m = mapInput(dir, {kitti00(), "--pose", "identity", "--frames", "0:1", "--mode", mode}, name);
    ASSERT_EQ(m.run.exit_code, 0) << describe(m.run);
    ClusteredNdtOcTree tree(0.6);
    tree.setUpdateMode(updateModeFromString(mode));
    tree.setSensorModel(NdtSensorModel::kitti());
    io::SourceOptions options;
    options.pose = io::SourceOptions::Pose::Identity;
    const auto source = io::openScanSource(kitti00(), options);
    size_t skipped = 0;
    for (size_t i = 0; i < 2; ++i) {
      const io::Scan scan = source->read(i);
      tree.insertPointCloud(scan.points, scan.labels, scan.origin);
      skipped += tree.lastScanStats().points_skipped;
    }
    EXPECT_GT(skipped, 0u);  // points outside 2.5-120 m
    std::ostringstream bytes;
    tree.write(bytes);
    EXPECT_EQ(bytes.str(), readFile(dir.file(name)));
  }
}

TEST(CliMap, OctoMapModeEqualsOctoMapsOwnGraph2tree) {
  if (std::string(CNDT_GRAPH2TREE).empty()) GTEST_SKIP() << "graph2tree (octomap-tools) not installed";
  TempDir dir;
  // OctoMap's tool takes every point and no range limit.
  const auto m = mapInput(dir, {dataPath("octomap/spherical_scan.graph"), "--mode", "octomap", "--min-range", "0",
                                "--max-range", "1000", "--resolution", "0.2"});
  ASSERT_EQ(m.run.exit_code, 0) << describe(m.run);
  const RunResult g = runProgram(CNDT_GRAPH2TREE, {"-i", dataPath("octomap/spherical_scan.graph"), "-o",
                                                   dir.file("reference.bt"), "-res", "0.2"});
  ASSERT_EQ(g.exit_code, 0) << describe(g);
  const RunResult e = runCndt({"export", dir.file("map.ot"), "-o", dir.file("map.bt")});
  ASSERT_EQ(e.exit_code, 0) << describe(e);
  // graph2tree writes with OcTree::writeBinary: the map's own writeBinary
  // writes the same bytes.
  ClusteredNdtOcTree map(dir.file("map.ot"));
  std::ostringstream ours;
  ASSERT_TRUE(map.writeBinary(ours));
  EXPECT_EQ(ours.str(), readFile(dir.file("reference.bt")));
  // The exported .bt is the tree as it is (writeBinaryConst), unpruned.
  // Read as OcTrees they must agree.
  octomap::OcTree reference(dir.file("reference.bt"));
  octomap::OcTree exported(dir.file("map.bt"));
  reference.expand();
  exported.expand();
  ASSERT_EQ(reference.getNumLeafNodes(), exported.getNumLeafNodes());
  for (auto it = reference.begin_leafs(), end = reference.end_leafs(); it != end; ++it) {
    const octomap::OcTreeNode* n = exported.search(it.getKey());
    ASSERT_NE(n, nullptr);
    EXPECT_EQ(reference.isNodeOccupied(*it), exported.isNodeOccupied(n));
  }
}

}  // namespace
}  // namespace cndt::test
