// `cndt eval` end to end: the `tiny` preset (dynamic) and a short
// `lifelong` scenario, through the built binary.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "CliTestSupport.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/eval/DynamicDensity.h"
#include "cndt_octomap/sim/Scenario.h"

namespace cndt::test {
namespace {

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(readFile(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream ls(line);
    std::string f;
    while (std::getline(ls, f, ',')) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

class CliEval : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    sim::writeScenario(sim::makeScenario("tiny", 1), dir_->file("tiny"));
    sim::writeScenario(sim::makeScenario("lifelong", 1, 5), dir_->file("lifelong"));
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static TempDir* dir_;
};
TempDir* CliEval::dir_ = nullptr;

TEST_F(CliEval, DynamicTableAndCsvAgreeWithCndtMap) {
  const std::string seq = dir_->file("tiny/sequences/00"), csv = dir_->file("dynamic.csv");
  const RunResult r = runCndt({"eval", "dynamic", seq, "--csv", csv, "--threads", "1", "-q"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  for (const char* v : {"| octomap |", "| ndt-om |", "| c-ndt-om |"}) EXPECT_NE(r.out.find(v), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SA %"), std::string::npos);
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), 4u);
  const auto& h = rows[0];
  const auto summary = readCsv(dir_->file("dynamic-summary.csv"));
  EXPECT_EQ(summary.size(), 4u);
  for (size_t i = 1; i < rows.size(); ++i) {
    const double sa = std::stod(rows[i][column(h, "sa")]), da = std::stod(rows[i][column(h, "da")]);
    EXPECT_GT(sa, 0.0);
    EXPECT_LE(sa, 1.0);
    EXPECT_GE(da, 0.0);
    EXPECT_LE(da, 1.0);
    EXPECT_EQ(rows[i][column(h, "scans")], "10");
  }
  // The octomap-mode map of the evaluation is the one `cndt map` writes.
  const std::string ot = dir_->file("octomap.ot");
  const RunResult m = runCndt({"map", seq, "--mode", "octomap", "-o", ot, "-q", "--threads", "1"});
  ASSERT_EQ(m.exit_code, 0) << describe(m);
  const auto map = readClusteredNdtOcTree(ot);
  const eval::DensityResult d = eval::dynamicCellDensity(*map, map->scanCount());
  EXPECT_EQ(rows[1][column(h, "variant")], "octomap");
  EXPECT_EQ(rows[1][column(h, "dynamic_cells")], std::to_string(d.dynamic_cells));
  EXPECT_EQ(rows[1][column(h, "occupied_cells")], std::to_string(d.occupied_cells));
}

TEST_F(CliEval, JobsDoNotChangeTheResults) {
  const std::string seq = dir_->file("tiny/sequences/00");
  const std::string a = dir_->file("one.csv"), b = dir_->file("two.csv");
  const std::vector<std::string> common{"eval", "dynamic", seq, "--variants", "ndt-om,c-ndt-om+pearson",
                                        "--no-accuracy", "-q", "--threads", "1"};
  auto args = common;
  args.insert(args.end(), {"--csv", a, "--jobs", "1"});
  ASSERT_EQ(runCndt(args).exit_code, 0);
  args = common;
  args.insert(args.end(), {"--csv", b, "--jobs", "2"});
  const RunResult r = runCndt(args);
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const auto ra = readCsv(a), rb = readCsv(b);
  ASSERT_EQ(ra.size(), rb.size());
  const size_t timing = column(ra[0], "map_seconds");
  for (size_t i = 0; i < ra.size(); ++i)
    for (size_t c = 0; c < timing; ++c) EXPECT_EQ(ra[i][c], rb[i][c]) << "row " << i << " column " << ra[0][c];
}

TEST_F(CliEval, LifelongWritesEveryFile) {
  const std::string csv = dir_->file("lifelong.csv");
  const RunResult r = runCndt({"eval", "lifelong", dir_->file("lifelong"), "--variants", "ndt-om,c-ndt-om+eta=0.5",
                               "--csv", csv, "--per-object", "-q", "--threads", "1", "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("| c-ndt-om+eta=0.5 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("scans to remove"), std::string::npos);
  EXPECT_EQ(readCsv(csv).size(), 3u);
  EXPECT_EQ(readCsv(dir_->file("lifelong-summary.csv")).size(), 3u);
  const auto curve = readCsv(dir_->file("lifelong-curve.csv"));
  EXPECT_EQ(curve.size(), 1u + 2u * 5u);  // a row per variant and scan of 01
  EXPECT_GT(readCsv(dir_->file("lifelong-objects.csv")).size(), 2u);
  EXPECT_GT(readCsv(dir_->file("lifelong-object-curve.csv")).size(), 2u);
  EXPECT_TRUE(std::filesystem::exists(dir_->file("lifelong-curve-mean.csv")));
}

TEST_F(CliEval, RealSequenceScoredInsideTheCameraViewByBothRules) {
  const std::string raw = dataPath("kitti-raw-0005/sequences/00");
  const std::string masked = dir_->file("masked.csv"), full = dir_->file("full.csv");
  const std::vector<std::string> common{"eval", "dynamic", raw, "--variants", "ndt-om", "--frames", "0:1", "-q"};
  auto args = common;
  args.insert(args.end(), {"--csv", masked, "--per-object"});
  RunResult r = runCndt(args);
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  for (const char* text : {"SA % (cell)", "AA % (benchmark)", "residual dynamic cells", "Masks of", "within 5 cm",
                           "moving-car 1, Van (track 0)", "moving-bicyclist 2, Cyclist (track 1)"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  args = common;
  args.insert(args.end(), {"--csv", full, "--no-mask"});
  r = runCndt(args);
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(r.out.find("Masks of"), std::string::npos) << r.out;
  const auto m = readCsv(masked), f = readCsv(full);
  ASSERT_EQ(m.size(), 2u);
  ASSERT_EQ(f.size(), 2u);
  const size_t sp = column(m[0], "static_points");
  EXPECT_GT(std::stoul(f[1][sp]), 3 * std::stoul(m[1][sp]));
  EXPECT_EQ(m[1][column(m[0], "mask")], raw + "/fov_mask");
  const auto objects = readCsv(dir_->file("masked-objects.csv"));
  EXPECT_EQ(objects.size(), 4u);  // header + van, cyclist, pedestrian

  // Masks that do not fit the scans are input errors naming the file.
  const std::string bad = dir_->file("bad_masks");
  std::filesystem::create_directories(bad);
  for (const char* name : {"000000.bin", "000001.bin"}) writeFile(bad + "/" + name, std::string(10, '\1'));
  args = common;
  args.insert(args.end(), {"--mask", bad});
  r = runCndt(args);
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find("bad_masks/000000.bin: holds 10 mask values but the scan has"), std::string::npos) << r.err;
  args.push_back("--no-mask");
  EXPECT_EQ(runCndt(args).exit_code, 2);
}

TEST_F(CliEval, BadArgumentsAreUsageErrors) {
  const std::string seq = dir_->file("tiny/sequences/00");
  RunResult r = runCndt({"eval", "dynamic", seq, "--variants", "c-ndt-om+ghosts", "-q"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown modifier"), std::string::npos) << r.err;
  r = runCndt({"eval", "dynamic", seq, "--frames", "5:2", "-q"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  r = runCndt({"eval", "dynamic", seq, "--csv", dir_->file("x.txt"), "-q"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  r = runCndt({"eval", "lifelong", dir_->file("tiny"), "-q"});  // no sequence 01
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("sequences/01"), std::string::npos) << r.err;
  r = runCndt({"eval"});
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace cndt::test
