// Bad input: every case exits non-zero with a
// message that names the file and the problem, and leaves an existing
// output exactly as it was. NaN/Inf points are the one warning, not error.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "CliTestSupport.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/io/KittiFormat.h"

namespace cndt::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSentinel = "an existing output that must survive\n";

// A KITTI sequence folder with `scans` copies of the 50-point tiny scan and
// its labels; tests then break one file of it.
std::string makeSequence(const TempDir& dir, size_t scans = 2) {
  const fs::path seq = dir.path() / "seq";
  fs::create_directories(seq / "velodyne");
  fs::create_directories(seq / "labels");
  for (size_t i = 0; i < scans; ++i) {
    const std::string name = io::kittiFrameName(i);
    fs::copy_file(kittiTiny() + "/velodyne/000000.bin", seq / "velodyne" / (name + ".bin"));
    fs::copy_file(kittiTiny() + "/labels/000000.label", seq / "labels" / (name + ".label"));
  }
  return seq.string();
}

// Runs `cndt args...` with an output that already holds the sentinel, and
// checks the failure: exit code, "cndt: error: <file>: ...<problem>", the
// output untouched and no temporary file beside it.
void expectFailure(const TempDir& dir, std::vector<std::string> args, const std::string& file,
                   const std::string& problem, int exit_code = 1) {
  static int calls = 0;  // a fresh output folder per call
  const std::string out_dir = (dir.path() / ("out" + std::to_string(++calls))).string();
  fs::create_directories(out_dir);
  const std::string output = out_dir + "/result" + (args[0] == "export" ? ".bt" : ".ot");
  writeFile(output, kSentinel);
  args.push_back("-o");
  args.push_back(output);
  const RunResult r = runCndt(args);
  EXPECT_EQ(r.exit_code, exit_code) << describe(r);
  EXPECT_NE(r.err.find("cndt: error: "), std::string::npos) << describe(r);
  EXPECT_NE(r.err.find(file), std::string::npos) << "the message does not name " << file << "\n" << describe(r);
  EXPECT_NE(r.err.find(problem), std::string::npos) << "the message does not say '" << problem << "'\n"
                                                    << describe(r);
  EXPECT_EQ(readFile(output), kSentinel) << "the existing output was changed";
  EXPECT_EQ(filesIn(out_dir), std::vector<std::string>{"result" + std::string(args[0] == "export" ? ".bt" : ".ot")})
      << "a temporary file was left behind";
}

std::vector<std::string> mapArgs(const std::string& input, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"map", input, "--pose", "identity", "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST(CliBadInput, MissingFolder) {
  TempDir dir;
  const std::string missing = dir.file("no-such-sequence");
  expectFailure(dir, mapArgs(missing), missing, "does not exist");
}

TEST(CliBadInput, BinWhoseSizeIsNotAMultipleOf16) {
  TempDir dir;
  const std::string seq = makeSequence(dir);
  const std::string bin = seq + "/velodyne/000001.bin";
  writeFile(bin, readFile(bin) + "12345");
  expectFailure(dir, mapArgs(seq), bin, "multiple of 16");
}

TEST(CliBadInput, LabelCountDiffersFromThePoints) {
  TempDir dir;
  const std::string seq = makeSequence(dir);
  const std::string label = seq + "/labels/000001.label";
  const std::string bytes = readFile(label);
  writeFile(label, bytes.substr(0, bytes.size() - 4));
  expectFailure(dir, mapArgs(seq), label, "49");
}

TEST(CliBadInput, EmptyScan) {
  TempDir dir;
  const std::string seq = makeSequence(dir);
  const std::string bin = seq + "/velodyne/000000.bin";
  writeFile(bin, "");
  expectFailure(dir, mapArgs(seq), bin, "no points");
}

TEST(CliBadInput, PosesWithFewerLinesThanScans) {
  TempDir dir;
  const std::string seq = makeSequence(dir, 3);
  writeFile(seq + "/poses.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0.5 0 1 0 0 0 0 1 0\n");
  expectFailure(dir, {"map", seq, "-q"}, seq + "/poses.txt", "2 poses");
}

TEST(CliBadInput, SequenceWithoutPosesNeedsPoseIdentity) {
  TempDir dir;
  const std::string seq = makeSequence(dir);
  expectFailure(dir, {"map", seq, "-q"}, seq + "/poses.txt", "--pose identity");
}

TEST(CliBadInput, MalformedCalib) {
  TempDir dir;
  const std::string seq = makeSequence(dir);
  writeFile(seq + "/poses.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0.5 0 1 0 0 0 0 1 0\n");
  writeFile(seq + "/calib.txt", "Tr: 1 0 0 0 0 1\n");
  expectFailure(dir, {"map", seq, "-q"}, seq + "/calib.txt", "Tr");
}

TEST(CliBadInput, PcdWithoutXyz) {
  TempDir dir;
  const fs::path folder = dir.path() / "pcd";
  fs::create_directories(folder);
  const std::string pcd = (folder / "000.pcd").string();
  writeFile(pcd,
            "# .PCD v0.7\nVERSION 0.7\nFIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n1 2 3\n");
  expectFailure(dir, {"map", folder.string(), "-q"}, pcd, "x");
}

TEST(CliBadInput, TruncatedScanGraph) {
  TempDir dir;
  const std::string graph = dir.file("cut.graph");
  writeFile(graph, readFile(dataPath("octomap/spherical_scan.graph")).substr(0, 100000));
  expectFailure(dir, {"map", graph, "-q"}, graph, "truncated");
}

TEST(CliBadInput, FramesOutOfRange) {
  TempDir dir;
  const std::string seq = makeSequence(dir, 2);
  expectFailure(dir, mapArgs(seq, {"--frames", "0:5"}), seq, "out of range");
  // Malformed ranges are usage errors, found before any input is opened.
  expectFailure(dir, mapArgs(seq, {"--frames", "1:0"}), "--frames", "FIRST", 2);
  expectFailure(dir, mapArgs(seq, {"--frames", "0:1:0"}), "--frames", "STEP", 2);
  expectFailure(dir, mapArgs(seq, {"--frames", "0:1:2:3"}), "--frames", "FIRST:LAST", 2);
  expectFailure(dir, mapArgs(seq, {"--frames", "0:x"}), "--frames", "'x'", 2);
}

// NaN and Inf points are skipped and counted: a warning, and a map.
TEST(CliBadInput, NonFinitePointsAreSkippedAndCounted) {
  TempDir dir;
  const std::string seq = makeSequence(dir);
  const std::string bin = seq + "/velodyne/000001.bin";
  auto points = io::readKittiBin(bin);
  points[3].x() = std::numeric_limits<float>::quiet_NaN();
  points[7].y() = std::numeric_limits<float>::infinity();
  points[9].z() = -std::numeric_limits<float>::infinity();
  io::writeKittiBin(bin, points);
  const RunResult r = runCndt({"map", seq, "--pose", "identity", "--min-range", "0", "-o", dir.file("map.ot")});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.err.find("cndt: warning: " + seq + ": skipped 3 NaN/Inf points in 1 of 2 scans (first in " + bin),
            std::string::npos)
      << r.err;
  EXPECT_EQ(fieldOf(r.out, "points"), "100 read, 97 used, 3 skipped (0 out of range, 3 NaN/Inf)") << r.out;
  EXPECT_EQ(readClusteredNdtOcTree(dir.file("map.ot"))->scanCount(), 2u);
}

TEST(CliBadInput, ScanWithoutFinitePointsIsSkipped) {
  TempDir dir;
  const std::string seq = makeSequence(dir);
  const std::string bin = seq + "/velodyne/000000.bin";
  auto points = io::readKittiBin(bin);
  for (auto& p : points) p.x() = std::numeric_limits<float>::quiet_NaN();
  io::writeKittiBin(bin, points);
  const RunResult r = runCndt({"map", seq, "--pose", "identity", "-o", dir.file("map.ot")});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.err.find("cndt: warning: " + bin + ": the scan has no finite points; skipped"), std::string::npos)
      << r.err;
  EXPECT_EQ(readClusteredNdtOcTree(dir.file("map.ot"))->scanCount(), 1u);
}

// ---- maps given to --update, export and info ---------------------------------------

class CliBadMap : public ::testing::Test {
 protected:
  void SetUp() override {
    good_ = dir_.file("good.ot");
    const RunResult r = runCndt({"map", kittiTiny(), "--pose", "identity", "-o", good_, "-q"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
  }
  // Each way a map can be bad, with the words the error must contain.
  void expectRefusedEverywhere(const std::string& bad, const std::string& problem) {
    expectFailure(dir_, mapArgs(kittiTiny(), {"--update", bad}), bad, problem);
    expectFailure(dir_, {"export", bad, "-q"}, bad, problem);
    const RunResult info = runCndt({"info", bad});
    EXPECT_EQ(info.exit_code, 1) << describe(info);
    EXPECT_NE(info.err.find("cndt: error: " + bad + ": "), std::string::npos) << describe(info);
    EXPECT_NE(info.err.find(problem), std::string::npos) << describe(info);
    EXPECT_TRUE(info.out.empty()) << info.out;
  }
  TempDir dir_;
  std::string good_;
};

TEST_F(CliBadMap, AnotherTreeType) {
  const std::string color = dir_.file("color.ot");
  ASSERT_EQ(runCndt({"export", good_, "-o", color, "-q"}).exit_code, 0);
  expectRefusedEverywhere(color, "ColorOcTree");
}

// A .bt is a map (test_info.cpp); a cut one is refused.
TEST_F(CliBadMap, TruncatedBinaryTree) {
  const std::string cut = dir_.file("cut.bt");
  const std::string bytes = readFile(dataPath("octomap/geb079.bt"));
  writeFile(cut, bytes.substr(0, bytes.size() / 2));
  expectRefusedEverywhere(cut, "truncated .bt data");
}

TEST_F(CliBadMap, NotAMapAtAll) {
  const std::string text = dir_.file("notes.ot");
  writeFile(text, "a shopping list\n");
  expectRefusedEverywhere(text, "not an OctoMap .ot or .bt file");
}

TEST_F(CliBadMap, Truncated) {
  const std::string cut = dir_.file("cut.ot");
  const std::string bytes = readFile(good_);
  writeFile(cut, bytes.substr(0, bytes.size() / 2));
  expectRefusedEverywhere(cut, "truncated");
}

TEST_F(CliBadMap, Missing) {
  expectRefusedEverywhere(dir_.file("missing.ot"), "cannot open");
}

// ---- outputs -----------------------------------------------------------------------

// A folder this process cannot create files in. chmod does not stop root,
// and sysfs refuses every new file, so root gets /sys.
std::string unwritableFolder(const TempDir& dir) {
  const fs::path folder = dir.path() / "read-only";
  fs::create_directories(folder);
  fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec);
  const std::string probe = (folder / "probe").string();
  if (FILE* f = std::fopen(probe.c_str(), "w")) {
    std::fclose(f);
    fs::remove(probe);
    return "/sys";
  }
  return folder.string();
}

TEST(CliBadOutput, FolderNotWritable) {
  TempDir dir;
  const std::string folder = unwritableFolder(dir);
  const std::string out = folder + "/map.ot";
  for (const auto& args : {std::vector<std::string>{"map", kittiTiny(), "--pose", "identity", "-o", out},
                           std::vector<std::string>{"export", dataPath("octomap/geb079.bt"), "-o", folder + "/m.bt"}}) {
    const RunResult r = runCndt(args);
    EXPECT_EQ(r.exit_code, 1) << describe(r);
    EXPECT_NE(r.err.find("cndt: error: " + folder + "/"), std::string::npos) << describe(r);
    EXPECT_NE(r.err.find("not writable"), std::string::npos) << describe(r);
  }
  fs::permissions(dir.path() / "read-only", fs::perms::owner_all);
}

TEST(CliBadOutput, FolderMissing) {
  TempDir dir;
  const std::string out = dir.file("no/such/folder/map.ot");
  const RunResult r = runCndt({"map", kittiTiny(), "--pose", "identity", "-o", out});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find("cndt: error: " + out + ": "), std::string::npos) << describe(r);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << describe(r);
}

TEST(CliBadOutput, MapMustBeOt) {
  TempDir dir;
  const RunResult r = runCndt({"map", kittiTiny(), "--pose", "identity", "-o", dir.file("map.bt")});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find("cndt: error: -o " + dir.file("map.bt")), std::string::npos) << describe(r);
  EXPECT_NE(r.err.find("cndt export"), std::string::npos) << describe(r);
  EXPECT_TRUE(filesIn(dir.path().string()).empty());
}

}  // namespace
}  // namespace cndt::test
