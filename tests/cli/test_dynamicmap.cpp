// The DynamicMap Benchmark's layout end to end: `cndt sim --format
// dynamicmap` writes what `cndt map` and `cndt clean` read back, `cndt
// convert` writes a real sequence in it, and `cndt eval benchmark` scores
// output clouds against gt_cloud.pcd; malformed ground truth is refused.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "CliTestSupport.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/io/PointCloudPcd.h"
#include "cndt_octomap/io/PointMask.h"
#include "cndt_octomap/io/Scan.h"

namespace cndt::test {
namespace {

namespace fs = std::filesystem;

size_t occupiedLeaves(const ClusteredNdtOcTree& map) {
  size_t n = 0;
  for (auto it = map.begin_leafs(), end = map.end_leafs(); it != end; ++it) n += map.isNodeOccupied(*it);
  return n;
}

class CliDynamicMap : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const RunResult k = runCndt({"sim", "--preset", "tiny", "-o", dir_->file("kitti"), "-q"});
    const RunResult d = runCndt({"sim", "--preset", "tiny", "--format", "dynamicmap", "-o", dir_->file("dm"), "-q"});
    ASSERT_EQ(k.exit_code, 0) << describe(k);
    ASSERT_EQ(d.exit_code, 0) << describe(d);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static TempDir* dir_;
};
TempDir* CliDynamicMap::dir_ = nullptr;

TEST_F(CliDynamicMap, SimulatedSceneReadsBackAsTheSameScans) {
  const auto dm = io::openScanSource(dir_->file("dm/00"));
  const auto kitti = io::openScanSource(dir_->file("kitti/sequences/00"));
  ASSERT_EQ(dm->size(), 10u);
  ASSERT_EQ(kitti->size(), 10u);
  EXPECT_TRUE(dm->hasLabels());
  size_t gt_expected = 0, dynamic_expected = 0;
  for (size_t i = 0; i < dm->size(); ++i) {
    const io::Scan a = dm->read(i), b = kitti->read(i);
    ASSERT_EQ(a.points.size(), b.points.size()) << i;
    EXPECT_EQ(a.labels, b.labels) << i;
    EXPECT_LT((a.origin - b.origin).norm(), 1e-4) << i;  // VIEWPOINT is the sensor pose
    double worst = 0.0;
    for (size_t k = 0; k < a.points.size(); ++k) {
      worst = std::max(worst, static_cast<double>((a.points[k] - b.points[k]).norm()));
      if ((b.points[k] - b.origin).norm() <= 50.0f) {
        ++gt_expected;
        dynamic_expected += (b.labels[k] & 0xFFFF) >= 252 && (b.labels[k] & 0xFFFF) <= 259;
      }
    }
    EXPECT_LT(worst, 1e-3) << i;  // float rounding of two paths to the world frame
  }
  const io::PointCloudData gt = io::readPointCloudPcd(dir_->file("dm/00/gt_cloud.pcd"));
  ASSERT_EQ(gt.intensity.size(), gt.points.size());
  ASSERT_EQ(gt.labels.size(), gt.points.size());
  size_t dynamic = 0;
  for (float v : gt.intensity) dynamic += v == 1.0f;
  EXPECT_NEAR(static_cast<double>(gt.points.size()), static_cast<double>(gt_expected), 5.0);  // 50 m boundary
  EXPECT_EQ(dynamic, dynamic_expected);
  EXPECT_GT(dynamic, 50u);

  // `cndt map` reads the layout; the map is that of the SemanticKITTI layout
  // but for the rounding above.
  const RunResult a = runCndt({"map", dir_->file("dm/00"), "-o", dir_->file("dm.ot"), "-q", "--threads", "2"});
  const RunResult b = runCndt({"map", dir_->file("kitti/sequences/00"), "-o", dir_->file("kitti.ot"), "-q"});
  ASSERT_EQ(a.exit_code, 0) << describe(a);
  ASSERT_EQ(b.exit_code, 0) << describe(b);
  const auto ma = readClusteredNdtOcTree(dir_->file("dm.ot")), mb = readClusteredNdtOcTree(dir_->file("kitti.ot"));
  EXPECT_EQ(ma->scanCount(), 10u);
  EXPECT_NEAR(static_cast<double>(occupiedLeaves(*ma)), static_cast<double>(occupiedLeaves(*mb)),
              0.01 * static_cast<double>(occupiedLeaves(*mb)));
  EXPECT_GT(ma->clusters().count(), 0u);  // the label field reached the map
}

TEST_F(CliDynamicMap, PoseErrorMovesThePosesAndNotTheScans) {
  const RunResult k = runCndt({"sim", "--preset", "tiny", "--pose-error", "slam", "-o", dir_->file("kitti-slam"), "-q"});
  const RunResult d = runCndt({"sim", "--preset", "tiny", "--pose-error", "slam", "--format", "dynamicmap", "-o",
                               dir_->file("dm-slam"), "-q"});
  ASSERT_EQ(k.exit_code, 0) << describe(k);
  ASSERT_EQ(d.exit_code, 0) << describe(d);
  EXPECT_NE(k.out.find("pose error slam"), std::string::npos) << k.out;
  // SemanticKITTI: sensor-frame scans unchanged, poses.txt reported, the true
  // poses beside them.
  const std::string clean = dir_->file("kitti/sequences/00"), noisy = dir_->file("kitti-slam/sequences/00");
  EXPECT_FALSE(fs::exists(clean + "/poses_groundtruth.txt"));
  ASSERT_TRUE(fs::exists(noisy + "/poses_groundtruth.txt"));
  EXPECT_EQ(readFile(noisy + "/poses_groundtruth.txt"), readFile(clean + "/poses.txt"));
  EXPECT_NE(readFile(noisy + "/poses.txt"), readFile(clean + "/poses.txt"));
  EXPECT_EQ(readFile(noisy + "/velodyne/000007.bin"), readFile(clean + "/velodyne/000007.bin"));
  EXPECT_EQ(readFile(noisy + "/labels/000007.label"), readFile(clean + "/labels/000007.label"));
  // DynamicMap: points and VIEWPOINT by the reported pose, so the layout
  // reads back as the SemanticKITTI sequence with its reported poses.
  const auto dm = io::openScanSource(dir_->file("dm-slam/00"));
  const auto kitti = io::openScanSource(noisy);
  ASSERT_EQ(dm->size(), kitti->size());
  double moved = 0.0;
  for (size_t i = 0; i < dm->size(); ++i) {
    const io::Scan a = dm->read(i), b = kitti->read(i);
    ASSERT_EQ(a.points.size(), b.points.size()) << i;
    EXPECT_EQ(a.labels, b.labels) << i;
    EXPECT_LT((a.origin - b.origin).norm(), 1e-4) << i;
    double worst = 0.0;
    for (size_t p = 0; p < a.points.size(); ++p)
      worst = std::max(worst, static_cast<double>((a.points[p] - b.points[p]).norm()));
    EXPECT_LT(worst, 1e-3) << i;
    moved = std::max(moved, static_cast<double>((a.origin - dm->read(0).origin).norm()));
  }
  EXPECT_GT(moved, 1.0);
  // The ground truth keeps its labels: as many dynamic points as without the error.
  const io::PointCloudData gt_clean = io::readPointCloudPcd(dir_->file("dm/00/gt_cloud.pcd"));
  const io::PointCloudData gt_noisy = io::readPointCloudPcd(dir_->file("dm-slam/00/gt_cloud.pcd"));
  size_t dyn_clean = 0, dyn_noisy = 0;
  for (float v : gt_clean.intensity) dyn_clean += v == 1.0f;
  for (float v : gt_noisy.intensity) dyn_noisy += v == 1.0f;
  EXPECT_NEAR(static_cast<double>(dyn_noisy), static_cast<double>(dyn_clean), 3.0);  // 50 m boundary, float rounding
  EXPECT_GT(dyn_noisy, 50u);
}

TEST_F(CliDynamicMap, PoseErrorOptionsReachTheModel) {
  EXPECT_NE(runCndt({"sim", "--help"}).out.find("--pose-error"), std::string::npos);
  const auto poses = [](const std::string& dir) { return readFile(dir + "/sequences/00/poses.txt"); };
  const auto truth = [](const std::string& dir) { return readFile(dir + "/sequences/00/poses_groundtruth.txt"); };
  const std::vector<std::string> base = {"sim", "--preset", "tiny", "--scans", "3", "-q", "--pose-error", "slam"};
  const auto run = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    args.push_back("-o");
    args.push_back(dir_->file(name));
    const RunResult r = runCndt(args);
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    return dir_->file(name);
  };
  const std::string zero = run("pe-zero", {"--pose-error-scale", "0"});
  EXPECT_EQ(poses(zero), truth(zero));
  const std::string plain = run("pe-plain", {}), loud = run("pe-loud", {"--slam-jitter", "0.5"});
  EXPECT_NE(poses(plain), truth(plain));
  EXPECT_NE(poses(loud), poses(plain));
  EXPECT_EQ(truth(loud), truth(plain));
  EXPECT_NE(readFile(plain + "/scenario.txt").find("pose error: slam"), std::string::npos);
  EXPECT_EQ(runCndt({"sim", "--preset", "tiny", "--pose-error", "gps", "-o", dir_->file("pe-bad")}).exit_code, 2);
}

TEST_F(CliDynamicMap, CleanOutputScoredByTheBenchmarkRuleMatchesEvalDynamic) {
  const std::string out = dir_->file("dm/00/cndt_output.pcd"), csv = dir_->file("bench.csv");
  const RunResult c = runCndt({"clean", dir_->file("dm/00"), "-o", out, "-q", "--mode", "ndt-om"});
  ASSERT_EQ(c.exit_code, 0) << describe(c);
  const RunResult s =
      runCndt({"eval", "benchmark", "--gt", dir_->file("dm/00/gt_cloud.pcd"), out, "--csv", csv, "--per-object"});
  ASSERT_EQ(s.exit_code, 0) << describe(s);
  EXPECT_NE(s.out.find("within 5 cm"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("moving-car 2"), std::string::npos) << s.out;
  const std::string row = readFile(csv);
  // The same scans scored by `cndt eval dynamic` (benchmark rule, same ground
  // truth), the map built with clean's settings: 0.2 m, cleaning, refinement.
  const RunResult e = runCndt({"eval", "dynamic", dir_->file("kitti/sequences/00"), "-r", "0.2", "--variants",
                               "ndt-om+cleaning", "-q", "--csv", dir_->file("dyn.csv")});
  ASSERT_EQ(e.exit_code, 0) << describe(e);
  const std::string line = readFile(dir_->file("dyn.csv"));
  // The named column of the first data row.
  const auto value = [](const std::string& csv_text, const std::string& name) {
    std::istringstream lines(csv_text);
    std::string header, data, h, d;
    std::getline(lines, header);
    std::getline(lines, data);
    std::istringstream hs(header), ds(data);
    while (std::getline(hs, h, ',') && std::getline(ds, d, ','))
      if (h == name) return std::stod(d);
    ADD_FAILURE() << "no column " << name;
    return 0.0;
  };
  EXPECT_NEAR(value(row, "aa"), value(line, "bench_aa"), 0.005) << row << line;
  EXPECT_NEAR(value(row, "sa"), value(line, "bench_sa"), 0.005) << row << line;
}

TEST_F(CliDynamicMap, GroundTruthWithoutIntensityOrWithOtherValuesIsRefused) {
  io::PointCloudData cloud;
  cloud.points.push_back(1, 2, 3);
  cloud.points.push_back(4, 5, 6);
  io::writePointCloudPcd(dir_->file("no_intensity.pcd"), cloud);
  RunResult r = runCndt({"eval", "benchmark", "--gt", dir_->file("no_intensity.pcd"), dir_->file("no_intensity.pcd")});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find("no_intensity.pcd: has no intensity field"), std::string::npos) << r.err;
  cloud.intensity = {0.0f, 0.5f};
  io::writePointCloudPcd(dir_->file("half.pcd"), cloud);
  r = runCndt({"eval", "benchmark", "--gt", dir_->file("half.pcd"), dir_->file("half.pcd")});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find("intensity 0.5"), std::string::npos) << r.err;
  cloud.intensity = {0.0f, 1.0f};
  io::writePointCloudPcd(dir_->file("gt.pcd"), cloud);
  r = runCndt({"eval", "benchmark", "--gt", dir_->file("gt.pcd"), dir_->file("missing.pcd")});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find("missing.pcd"), std::string::npos) << r.err;
  // An empty output cloud is a result (nothing kept), not an error.
  io::writePointCloudPcd(dir_->file("empty.pcd"), io::PointCloudData{});
  r = runCndt({"eval", "benchmark", "--gt", dir_->file("gt.pcd"), dir_->file("empty.pcd")});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("| 0 | 0.00 | 100.00 | 0.00 |"), std::string::npos) << r.out;
}

TEST(CliConvert, RealSequenceInTheCameraViewForm) {
  TempDir dir;
  const std::string raw = dataPath("kitti-raw-0005/sequences/00");
  const RunResult r = runCndt({"convert", raw, "--frames", "0:1", "-o", dir.file("cam"), "--crop-to-mask",
                               "--scan-max-range", "50", "-q"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(filesIn(dir.file("cam/pcd")), (std::vector<std::string>{"000000.pcd", "000001.pcd"}));
  io::SourceOptions masked;
  masked.mask_folder = io::findDefaultMaskFolder(raw);
  const auto source = io::openScanSource(raw, masked);
  size_t expected = 0;
  for (size_t i = 0; i < 2; ++i) {
    const io::Scan s = source->read(i);
    size_t n = 0;
    for (size_t k = 0; k < s.points.size(); ++k) n += s.mask[k] && (s.points[k] - s.origin).norm() <= 50.0f;
    const io::PointCloudData frame = io::readPointCloudPcd(dir.file("cam/pcd/" + std::string(i ? "000001" : "000000") + ".pcd"));
    EXPECT_NEAR(static_cast<double>(frame.points.size()), static_cast<double>(n), 3.0) << i;
    const Eigen::Vector3d t = frame.viewpoint.translation();
    EXPECT_LT((octomap::point3d(static_cast<float>(t.x()), static_cast<float>(t.y()), static_cast<float>(t.z())) -
               s.origin).norm(), 1e-4);
    expected += n;
  }
  const io::PointCloudData gt = io::readPointCloudPcd(dir.file("cam/gt_cloud.pcd"));
  EXPECT_NEAR(static_cast<double>(gt.points.size()), static_cast<double>(expected), 6.0);

  // Cropping needs a mask; a sequence folder is needed for one.
  RunResult bad = runCndt({"convert", raw, "-o", dir.file("x"), "--crop-to-mask", "--no-mask"});
  EXPECT_EQ(bad.exit_code, 2) << describe(bad);
  bad = runCndt({"convert", dataPath("pcd"), "-o", dir.file("y"), "--mask", dir.file("cam")});
  EXPECT_EQ(bad.exit_code, 1) << describe(bad);
  EXPECT_NE(bad.err.find("SemanticKITTI sequence folders only"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace cndt::test
