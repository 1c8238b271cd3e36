// `cndt map --update`: lifelong mapping, continuing a saved map.

#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include "CliTestSupport.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::test {
namespace {

RunResult mapFrames(const std::string& frames, const std::string& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"map", kitti00(), "--pose", "identity", "--frames", frames, "-o", out, "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  return runCndt(args);
}

// A map continued from its file is the map built in one go: the file holds
// everything the update needs, and the input file is left
// exactly as it was.
TEST(CliUpdate, ContinuingASavedMapEqualsMappingInOneGo) {
  TempDir dir;
  ASSERT_EQ(mapFrames("0:2", dir.file("direct.ot")).exit_code, 0);
  ASSERT_EQ(mapFrames("0:0", dir.file("first.ot")).exit_code, 0);
  const std::string before = readFile(dir.file("first.ot"));
  const RunResult r = mapFrames("1:2", dir.file("continued.ot"), {"--update", dir.file("first.ot")});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(readFile(dir.file("first.ot")), before) << "the --update input was modified";
  const auto direct = readClusteredNdtOcTree(dir.file("direct.ot"));
  const auto continued = readClusteredNdtOcTree(dir.file("continued.ot"));
  EXPECT_EQ(continued->scanCount(), 3u);
  EXPECT_TRUE(*direct == *continued);
}

TEST(CliUpdate, SavedSettingsAreKeptUnlessGiven) {
  TempDir dir;
  ASSERT_EQ(mapFrames("0:0", dir.file("first.ot"), {"--mode", "ndt-om", "--clamp-min", "-50", "--resolution", "0.8",
                                                    "--membership-test", "pearson"})
                .exit_code,
            0);
  const RunResult r = mapFrames("1:1", dir.file("next.ot"), {"--update", dir.file("first.ot"), "--eta", "0.3"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const auto next = readClusteredNdtOcTree(dir.file("next.ot"));
  EXPECT_EQ(next->getUpdateMode(), UpdateMode::NdtOm);
  EXPECT_DOUBLE_EQ(next->getResolution(), 0.8);
  EXPECT_DOUBLE_EQ(next->getSensorModel().clamp_min_log_odds, -50.0);
  EXPECT_DOUBLE_EQ(next->getSensorModel().eta, 0.3);
  EXPECT_EQ(next->getClusteringSettings().membership_test, MembershipTest::PearsonPValue);
  // The mode can be overridden too.
  const RunResult m = mapFrames("2:2", dir.file("c.ot"), {"--update", dir.file("next.ot"), "--mode", "c-ndt-om"});
  ASSERT_EQ(m.exit_code, 0) << describe(m);
  EXPECT_EQ(readClusteredNdtOcTree(dir.file("c.ot"))->getUpdateMode(), UpdateMode::ClusteredNdtOm);
}

// An OctoMap map (.bt, or octomap::OcTree's .ot) holds occupancy only: it
// continues in octomap mode, or the mode given, with the command's defaults.
TEST(CliUpdate, AnOctoMapMapContinuesWithTheCommandsDefaults) {
  TempDir dir;
  const std::string bt = dataPath("octomap/geb079.bt");
  auto update = [&](const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> args = {"map", kittiTiny(), "--pose", "identity", "--update", bt, "-o", out, "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    return runCndt(args);
  };
  const RunResult r = update(dir.file("octomap.ot"), {});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const auto octo = readClusteredNdtOcTree(dir.file("octomap.ot"));
  EXPECT_EQ(octo->getUpdateMode(), UpdateMode::OctoMap);
  EXPECT_EQ(octo->scanCount(), 1u);
  EXPECT_DOUBLE_EQ(octo->getSensorModel().min_range_m, NdtSensorModel::kitti().min_range_m);
  EXPECT_DOUBLE_EQ(octo->getSensorModel().max_range_m, NdtSensorModel::kitti().max_range_m);
  const octomap::OcTree stock(bt);
  EXPECT_GT(octo->size(), stock.size());
  const RunResult n = update(dir.file("ndt.ot"), {"--mode", "c-ndt-om", "--eta", "0.3"});
  ASSERT_EQ(n.exit_code, 0) << describe(n);
  const auto ndt = readClusteredNdtOcTree(dir.file("ndt.ot"));
  EXPECT_EQ(ndt->getUpdateMode(), UpdateMode::ClusteredNdtOm);
  EXPECT_DOUBLE_EQ(ndt->getSensorModel().eta, 0.3);
  EXPECT_DOUBLE_EQ(ndt->getSensorModel().min_range_m, 2.5);
  EXPECT_GT(ndt->payloadCellCount(), 0u);
  EXPECT_GT(ndt->size(), stock.size());
}

TEST(CliUpdate, ResolutionCannotChange) {
  TempDir dir;
  ASSERT_EQ(mapFrames("0:0", dir.file("first.ot")).exit_code, 0);
  const RunResult r = mapFrames("1:1", dir.file("next.ot"), {"--update", dir.file("first.ot"), "--resolution", "0.3"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find("resolution"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(dir.file("first.ot")), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("next.ot")));
}

TEST(CliUpdate, OutputMayReplaceTheInputMap) {
  TempDir dir;
  ASSERT_EQ(mapFrames("0:0", dir.file("map.ot")).exit_code, 0);
  const RunResult r = mapFrames("1:2", dir.file("map.ot"), {"--update", dir.file("map.ot")});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(readClusteredNdtOcTree(dir.file("map.ot"))->scanCount(), 3u);
  EXPECT_EQ(filesIn(dir.path().string()), std::vector<std::string>{"map.ot"});  // no temporary file left
}

}  // namespace
}  // namespace cndt::test
