// Input that does not fit its role, and the messages around it: a pose file
// given as a scan, poses.txt longer than the scans, a map into which no
// point went, an OctoMap .bt where a map is expected, --threads above the
// cores, output folders that do not exist, and --update switching a map's
// mode. Each is refused (or reported) in cndt's words, the file named.

#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "CliTestSupport.h"
#include "cndt_octomap/io/KittiFormat.h"

namespace cndt::test {
namespace {

namespace fs = std::filesystem;

// A KITTI sequence folder of `scans` copies of the tiny 50-point scan with
// `poses` identity poses (no poses.txt when 0).
std::string makeSequence(const TempDir& dir, size_t scans, size_t poses, const std::string& name = "seq") {
  const fs::path seq = dir.path() / name;
  fs::create_directories(seq / "velodyne");
  for (size_t i = 0; i < scans; ++i)
    fs::copy_file(kittiTiny() + "/velodyne/000000.bin", seq / "velodyne" / (io::kittiFrameName(i) + ".bin"));
  if (poses > 0)
    io::writeKittiPoses((seq / "poses.txt").string(), std::vector<Eigen::Matrix4d>(poses, Eigen::Matrix4d::Identity()));
  return seq.string();
}

void expectError(const RunResult& r, const std::string& file, const std::string& problem) {
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find("cndt: error: " + file + ": "), std::string::npos) << describe(r);
  EXPECT_NE(r.err.find(problem), std::string::npos) << "expected '" << problem << "'\n" << describe(r);
}

// --- a file whose content does not match its role -------------------------------

TEST(CliInputs, KittiPoseFileGivenAsAScanIsRefused) {
  TempDir dir;
  const std::string poses = dir.file("poses.txt");
  writeFile(poses,
            "1 0 0 0 0 1 0 0 0 0 1 0\n"
            "0.999 -0.0447 0 1.5 0.0447 0.999 0 0.2 0 0 1 0\n");
  const RunResult r = runCndt({"map", poses, "-o", dir.file("x.ot"), "-q"});
  expectError(r, poses, "looks like a KITTI pose file (12 numbers a line");
  EXPECT_NE(r.err.find("give the sequence folder"), std::string::npos) << describe(r);
  EXPECT_FALSE(fs::exists(dir.file("x.ot")));
}

TEST(CliInputs, TumTrajectoryGivenAsAScanIsRefused) {
  TempDir dir;
  const std::string traj = dir.file("trajectory.txt");
  writeFile(traj, "# timestamp tx ty tz qx qy qz qw\n0 1 2 3 0 0 0 1\n1 1.5 2 3 0 0 0.7071068 0.7071068\n");
  expectError(runCndt({"map", traj, "-o", dir.file("x.ot"), "-q"}), traj, "looks like a TUM trajectory");
}

TEST(CliInputs, ScanWithExtraColumnsIsStillAScan) {
  // 12 numbers a line whose first nine are no rotation: points with extra
  // fields, read as x y z.
  TempDir dir;
  const std::string scan = dir.file("scan.xyz");
  writeFile(scan, "10 0 0 1 2 3 4 5 6 7 8 9\n0 10 0 1 2 3 4 5 6 7 8 9\n0 0 10 1 2 3 4 5 6 7 8 9\n");
  const RunResult r = runCndt({"map", scan, "-o", dir.file("x.ot"), "-q"});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
}

TEST(CliInputs, MapGivenAsAScanLogSaysToUseUpdate) {
  TempDir dir;
  const std::string map = dir.file("old.ot");
  writeFile(map, "# Octomap OcTree file\n");
  const RunResult r = runCndt({"map", map, "-o", dir.file("x.ot"), "-q"});
  expectError(r, map, "is an OctoMap map, not a scan log");
  EXPECT_NE(r.err.find("--update"), std::string::npos) << describe(r);
}

// --- pose and scan counts ------------------------------------------------------------

TEST(CliInputs, PosesLongerThanTheScansAreRefused) {
  TempDir dir;
  const std::string seq = makeSequence(dir, 2, 5);
  const RunResult r = runCndt({"map", seq, "-o", dir.file("x.ot"), "-q"});
  expectError(r, seq + "/poses.txt", "has 5 poses but " + seq + "/velodyne has 2 scans");
  EXPECT_NE(r.err.find("--partial-sequence"), std::string::npos) << describe(r);
  EXPECT_FALSE(fs::exists(dir.file("x.ot")));
  // Frame selection does not change the count of either file.
  expectError(runCndt({"map", seq, "--frames", "0:0", "-o", dir.file("x.ot"), "-q"}), seq + "/poses.txt",
              "has 5 poses");
}

TEST(CliInputs, PartialSequenceTakesItsPosesByFrameNumber) {
  TempDir dir;
  const std::string seq = makeSequence(dir, 2, 5);
  const RunResult r = runCndt({"map", seq, "--partial-sequence", "-o", dir.file("x.ot"), "-q"});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  // A folder whose frames do not start at 0 shows it is part of a sequence.
  const std::string later = makeSequence(dir, 0, 5, "later");
  fs::copy_file(kittiTiny() + "/velodyne/000000.bin", fs::path(later) / "velodyne" / "000003.bin");
  EXPECT_EQ(runCndt({"map", later, "-o", dir.file("y.ot"), "-q"}).exit_code, 0);
}

TEST(CliInputs, EvalAndLocalizeOpenPartialSequencesToo) {
  TempDir dir;
  const std::string seq = makeSequence(dir, 2, 5);
  fs::create_directories(fs::path(seq) / "labels");
  for (size_t i = 0; i < 2; ++i)
    fs::copy_file(kittiTiny() + "/labels/000000.label", fs::path(seq) / "labels" / (io::kittiFrameName(i) + ".label"));
  const std::vector<std::string> eval = {"eval", "dynamic", seq, "--variants", "ndt-om", "-q"};
  expectError(runCndt(eval), seq + "/poses.txt", "open it as a partial sequence");
  std::vector<std::string> partial = eval;
  partial.push_back("--partial-sequence");
  const RunResult r = runCndt(partial);
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(runCndt({"localize", "--help"}).out.find("--partial-sequence"), std::string::npos);
}

TEST(CliInputs, MatchingCountsWithAFrameSubsetAreAccepted) {
  TempDir dir;
  const std::string seq = makeSequence(dir, 3, 3);
  const RunResult r = runCndt({"map", seq, "--frames", "1:1", "-o", dir.file("x.ot")});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("scans:    1 inserted"), std::string::npos) << describe(r);
}

// --- an empty result -------------------------------------------------------------------

TEST(CliInputs, MapIntoWhichNoPointWentIsAnError) {
  TempDir dir;
  const std::string scan = dir.file("near.xyz");  // every point closer than the 2.5 m minimum range
  writeFile(scan, "0.5 0 0\n0 1 0\n0 0 1.5\nnan 0 0\n");
  const std::string out = dir.file("x.ot");
  writeFile(out, "old");
  const RunResult r = runCndt({"map", scan, "-o", out, "-q"});
  expectError(r, scan, "no point was inserted: all 4 points were NaN/Inf (1) or out of range (3 outside 2.5-120 m)");
  EXPECT_NE(r.err.find("--allow-empty"), std::string::npos) << describe(r);
  EXPECT_EQ(readFile(out), "old");

  const RunResult allowed = runCndt({"map", scan, "--allow-empty", "-o", out, "-q"});
  EXPECT_EQ(allowed.exit_code, 0) << describe(allowed);
  EXPECT_NE(readFile(out), "old");
}

TEST(CliInputs, CleanRefusesAnEmptyMapToo) {
  TempDir dir;
  const std::string seq = makeSequence(dir, 1, 1);
  const RunResult r = runCndt({"clean", seq, "--min-range", "500", "--max-range", "600", "-o", dir.file("s.pcd"), "-q"});
  expectError(r, seq, "no point was inserted");
  EXPECT_FALSE(fs::exists(dir.file("s.pcd")));
}

// --- OctoMap's .bt where a map is expected: read as the occupancy map it is ---------------

TEST(CliInputs, BinaryOctoMapIsReadWhereAMapIsExpected) {
  TempDir dir;
  const std::string seq = makeSequence(dir, 1, 1);
  ASSERT_EQ(runCndt({"map", seq, "-o", dir.file("a.ot"), "-q"}).exit_code, 0);
  ASSERT_EQ(runCndt({"export", dir.file("a.ot"), "-o", dir.file("a.bt"), "-q"}).exit_code, 0);
  const RunResult info = runCndt({"info", dir.file("a.bt")});
  EXPECT_EQ(info.exit_code, 0) << describe(info);
  EXPECT_EQ(fieldOf(info.out, "mode"), "octomap") << describe(info);
  const RunResult update = runCndt({"map", seq, "--update", dir.file("a.bt"), "-o", dir.file("b.ot"), "-q"});
  EXPECT_EQ(update.exit_code, 0) << describe(update);
  EXPECT_EQ(runCndt({"export", dir.file("a.bt"), "-o", dir.file("c.ot"), "-q"}).exit_code, 0);
}

// --- messages ------------------------------------------------------------------------------

TEST(CliInputs, ThreadsAboveTheCoresAreTakenDownInOurWords) {
  TempDir dir;
  const std::string seq = makeSequence(dir, 1, 1);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  for (const std::string& threads : {std::string("1000"), std::to_string(cores + 1)}) {
    const RunResult r = runCndt({"map", seq, "--threads", threads, "-o", dir.file("x.ot"), "-q"});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(r.err.find("TBB"), std::string::npos) << describe(r);
    EXPECT_NE(r.err.find("cndt: warning: --threads " + threads + ": this machine has " + std::to_string(cores)),
              std::string::npos)
        << describe(r);
  }
  const RunResult fits = runCndt({"map", seq, "--threads", std::to_string(cores), "-o", dir.file("x.ot"), "-q"});
  EXPECT_EQ(fits.err, "") << describe(fits);
}

TEST(CliInputs, OutputFolderWhoseParentIsMissingIsRefusedByEveryCommand) {
  TempDir dir;
  const std::string missing = dir.file("no/such");
  const RunResult sim = runCndt({"sim", "--preset", "tiny", "--scans", "2", "-o", missing + "/scene", "-q"});
  expectError(sim, missing + "/scene", "folder " + missing + " does not exist");
  EXPECT_FALSE(fs::exists(dir.file("no")));
  const RunResult map = runCndt({"map", makeSequence(dir, 1, 1), "-o", missing + "/x.ot", "-q"});
  expectError(map, missing + "/x.ot", "folder " + missing + " does not exist");
  const RunResult convert = runCndt({"convert", kittiTiny(), "-o", missing + "/bench", "-q"});
  expectError(convert, missing + "/bench", "folder " + missing + " does not exist");
  EXPECT_FALSE(fs::exists(dir.file("no")));
  // The output folder itself is made when its parent exists.
  const RunResult made = runCndt({"sim", "--preset", "tiny", "--scans", "2", "-o", dir.file("scene") + "/", "-q"});
  EXPECT_EQ(made.exit_code, 0) << describe(made);
  EXPECT_TRUE(fs::is_directory(dir.file("scene") + "/sequences/00"));
}

TEST(CliInputs, UpdateInAnotherModeSaysTheModeSwitches) {
  TempDir dir;
  const std::string seq = makeSequence(dir, 1, 1);
  ASSERT_EQ(runCndt({"map", seq, "-o", dir.file("a.ot"), "-q"}).exit_code, 0);
  const RunResult r = runCndt({"map", seq, "--update", dir.file("a.ot"), "--mode", "octomap", "-o", dir.file("b.ot"), "-q"});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.err.find("cndt: warning: --mode octomap: " + dir.file("a.ot") + " was built in c-ndt-om mode"),
            std::string::npos)
      << describe(r);
  const RunResult same = runCndt({"map", seq, "--update", dir.file("a.ot"), "--mode", "c-ndt-om", "-o", dir.file("c.ot"), "-q"});
  EXPECT_EQ(same.exit_code, 0) << describe(same);
  EXPECT_EQ(same.err.find("warning"), std::string::npos) << describe(same);
}

}  // namespace
}  // namespace cndt::test
