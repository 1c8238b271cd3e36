// The command itself: help, version, subcommands, usage errors.

#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "CliTestSupport.h"
#include "cndt_octomap/ClusteringSettings.h"
#include "cndt_octomap/SensorModel.h"

namespace cndt::test {
namespace {

TEST(CliBasics, HelpListsEverySubcommand) {
  const RunResult r = runCndt({"--help"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  for (const char* sub : {"map", "export", "info", "labels"}) EXPECT_NE(r.out.find(sub), std::string::npos) << sub;
}

TEST(CliBasics, VersionIsTheProjectVersion) {
  const RunResult r = runCndt({"--version"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find(std::string("cndt ") + CNDT_PROJECT_VERSION), std::string::npos) << r.out;
}

// Every option of every subcommand has a description; options that take a
// value show their default (CLI11 prints "=VALUE").
TEST(CliBasics, EverySubcommandHelpExplainsItsOptionsWithDefaults) {
  for (const char* sub : {"map", "export", "info", "labels"}) {
    const RunResult r = runCndt({sub, "--help"});
    ASSERT_EQ(r.exit_code, 0) << sub << "\n" << describe(r);
    // An option line with nothing after it would be an option without help.
    const std::regex bare_option(R"(^\s+-[-\w,]+(\s+\S+)?\s*$)");
    std::istringstream lines(r.out);
    std::string line, previous;
    while (std::getline(lines, line)) {
      // CLI11 puts the description on the next line when the option is long.
      if (std::regex_match(previous, bare_option)) {
        const bool continued = line.find_first_not_of(' ') != std::string::npos &&
                               line.find_first_not_of(' ') >= 20;
        EXPECT_TRUE(continued) << sub << ": option without a description: " << previous;
      }
      previous = line;
    }
  }
  const RunResult map = runCndt({"map", "--help"});
  // The defaults shown are the settings structs' (the sensor model's with
  // the KITTI range limits, NdtSensorModel::kitti()).
  auto shownAs = [](const std::string& option, double value) {
    std::ostringstream text;
    text << option << " FLOAT=" << value;
    return text.str();
  };
  const NdtSensorModel model = NdtSensorModel::kitti();
  const ClusteringSettings clustering;
  for (const std::string& shown :
       {std::string("--resolution FLOAT:POSITIVE=0.6"), std::string("--mode TEXT:{octomap,ndt-om,c-ndt-om}=c-ndt-om"),
        shownAs("--eta", model.eta), shownAs("--clamp-min", model.clamp_min_log_odds),
        shownAs("--min-range", model.min_range_m), shownAs("--max-range", model.max_range_m),
        shownAs("--w-cluster", clustering.w_cluster), std::string("=all cores"), std::string("--membership-test"),
        std::string("=beta-binomial"), std::string("--frames"), std::string("--update"), std::string("--no-labels"),
        std::string("--pose"), std::string("--paper"), std::string("--no-clustering"),
        std::string("--instance-aware"), std::string("--quiet")})
    EXPECT_NE(map.out.find(shown), std::string::npos) << shown << "\n" << map.out;
  for (const char* unit : {"(m)", "Edge of the finest cell (m)"})
    EXPECT_NE(map.out.find(unit), std::string::npos) << unit;
  const RunResult exp = runCndt({"export", "--help"});
  EXPECT_NE(exp.out.find("=label"), std::string::npos) << exp.out;
  EXPECT_NE(exp.out.find("--all"), std::string::npos) << exp.out;
}

TEST(CliBasics, NoSubcommandIsAUsageError) {
  const RunResult r = runCndt({});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find("cndt: error:"), std::string::npos) << r.err;
}

TEST(CliBasics, UnknownOptionIsAUsageError) {
  const RunResult r = runCndt({"map", kittiTiny(), "-o", "/tmp/x.ot", "--no-such-option"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find("cndt: error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--no-such-option"), std::string::npos) << r.err;
}

TEST(CliBasics, OutOfRangeSettingIsAUsageErrorNamingIt) {
  TempDir dir;
  const RunResult r = runCndt({"map", kittiTiny(), "--pose", "identity", "-o", dir.file("m.ot"), "--eta", "0.7"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find("eta"), std::string::npos) << r.err;
  EXPECT_TRUE(filesIn(dir.path().string()).empty());
}

// Numbers out of range or not numbers at all are named in the user's terms.
TEST(CliBasics, NumberMessagesSayWhatIsWrong) {
  TempDir dir;
  const RunResult zero = runCndt({"map", kittiTiny(), "-o", dir.file("m.ot"), "-r", "0"});
  EXPECT_EQ(zero.exit_code, 2) << describe(zero);
  EXPECT_NE(zero.err.find("must be a number greater than 0"), std::string::npos) << zero.err;
  EXPECT_EQ(zero.err.find("1797693"), std::string::npos) << zero.err;  // not the largest double in full
  const RunResult word = runCndt({"map", kittiTiny(), "-o", dir.file("m.ot"), "--threads", "two"});
  EXPECT_EQ(word.exit_code, 2) << describe(word);
  EXPECT_NE(word.err.find("'two' is not a whole number"), std::string::npos) << word.err;
  const RunResult many = runCndt({"map", kittiTiny(), "-o", dir.file("m.ot"), "--threads", "5000"});
  EXPECT_EQ(many.exit_code, 2) << describe(many);
  EXPECT_NE(many.err.find("must be from 1 to 4096"), std::string::npos) << many.err;
  const RunResult nan = runCndt({"eval", "dynamic", kittiTiny(), "-r", "nan"});
  EXPECT_EQ(nan.exit_code, 2) << describe(nan);
  EXPECT_NE(nan.err.find("must be a number greater than 0"), std::string::npos) << nan.err;
  // The --frames placeholder once, not twice.
  for (const char* command : {"map", "localize"}) {
    const std::string help = runCndt({command, "--help"}).out;
    EXPECT_NE(help.find("--frames FIRST:LAST[:STEP]"), std::string::npos) << command;
    EXPECT_EQ(help.find("FIRST:LAST[:STEP]:FIRST"), std::string::npos) << command;
  }
}

TEST(CliBasics, HelpMentionsOnlyOptionsTheCommandHas) {
  for (const char* kind : {"dynamic", "lifelong"}) {
    const RunResult r = runCndt({"eval", kind, "--help"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(r.out.find("--update"), std::string::npos) << "eval " << kind << ":\n" << r.out;
  }
  EXPECT_NE(runCndt({"map", "--help"}).out.find("With --update the map's saved values"), std::string::npos);
}

TEST(CliBasics, InfoSaysThatOnlyTheClusteredModeClusters) {
  TempDir dir;
  ASSERT_EQ(runCndt({"map", kittiTiny(), "--pose", "identity", "--mode", "octomap", "-o", dir.file("o.ot")}).exit_code,
            0);
  ASSERT_EQ(runCndt({"map", kittiTiny(), "--pose", "identity", "-o", dir.file("c.ot")}).exit_code, 0);
  EXPECT_NE(fieldOf(runCndt({"info", dir.file("o.ot")}).out, "clustering").find("off (octomap mode"),
            std::string::npos);
  EXPECT_EQ(fieldOf(runCndt({"info", dir.file("c.ot")}).out, "clustering").find("off"), std::string::npos);
}

TEST(CliBasics, LabelsPrintsTheBuiltInTable) {
  const RunResult r = runCndt({"labels", "--format", "tsv"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("252\tmoving-car\tmoving\t100\t150\t245"), std::string::npos) << r.out;
  const RunResult md = runCndt({"labels", "--format", "markdown"});
  EXPECT_NE(md.out.find("| 10 | car | movable | 100, 150, 245 | `#6496f5` |"), std::string::npos) << md.out;
}

// `cndt sim --rolling-shutter` reaches the LiDAR model: the scenario
// says so, and the scans differ from snapshots of the same scene.
TEST(CliBasics, SimRollingShutterIsPassedToTheLidar) {
  if (runCndt({"--help"}).out.find("sim ") == std::string::npos) GTEST_SKIP() << "built without the sim module";
  const RunResult help = runCndt({"sim", "--help"});
  EXPECT_NE(help.out.find("--rolling-shutter"), std::string::npos) << help.out;
  TempDir dir;
  ASSERT_EQ(runCndt({"sim", "--preset", "tiny", "--scans", "3", "-q", "-o", dir.file("snap")}).exit_code, 0);
  const RunResult r = runCndt({"sim", "--preset", "tiny", "--scans", "3", "-q", "--rolling-shutter", "-o", dir.file("rs")});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(readFile(dir.file("rs/scenario.txt")).find("rolling shutter on"), std::string::npos);
  EXPECT_NE(readFile(dir.file("snap/scenario.txt")).find("rolling shutter off"), std::string::npos);
  const std::string scan = "/sequences/00/velodyne/000002.bin";
  EXPECT_NE(readFile(dir.file("rs") + scan), readFile(dir.file("snap") + scan));
}

}  // namespace
}  // namespace cndt::test
