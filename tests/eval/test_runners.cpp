// The experiment runners end to end on simulated sequences (the `tiny`
// preset, a short `lifelong` scenario), checked against the references
// the design names: c-ndt-om without clustering is ndt-om, and the maps
// are the ones `insertScan` builds scan by scan.
#include <gtest/gtest.h>

#include <filesystem>

#include "TempDir.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/eval/Experiments.h"
#include "cndt_octomap/eval/PointAccuracy.h"
#include "cndt_octomap/io/Scan.h"
#include "cndt_octomap/sim/Scenario.h"

namespace cndt::test {
namespace {

class Runners : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    sim::writeScenario(sim::makeScenario("tiny", 3), dir_->file("tiny"));
    sim::writeScenario(sim::makeScenario("lifelong", 3, 6), dir_->file("lifelong"));
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::string path(const std::string& rel) { return dir_->file(rel); }
  static TempDir* dir_;
};
TempDir* Runners::dir_ = nullptr;

TEST_F(Runners, DynamicRunIsTheMapInsertScanBuilds) {
  const eval::MapVariant v = eval::parseMapVariant("c-ndt-om");
  eval::RunSettings settings;
  size_t calls = 0;
  const eval::DynamicRun run =
      eval::runDynamicEvaluation(path("tiny/sequences/00"), v, settings, [&](size_t) { ++calls; });
  EXPECT_EQ(run.scans, 10u);
  EXPECT_EQ(calls, 20u);  // map pass and accuracy pass
  ASSERT_TRUE(run.accuracy_measured);

  const auto source = io::openScanSource(path("tiny/sequences/00"));
  auto map = eval::makeMap(v, settings.resolution_m, 1);
  for (size_t i = 0; i < source->size(); ++i) {
    const io::Scan s = source->read(i);
    eval::insertScan(*map, s.points, s.labels, s.origin);
  }
  const eval::DensityResult d = eval::dynamicCellDensity(*map, map->scanCount());
  EXPECT_EQ(run.density.dynamic_cells, d.dynamic_cells);
  EXPECT_EQ(run.density.occupied_cells, d.occupied_cells);
  EXPECT_GT(run.density.occupied_cells, 100u);
  EXPECT_GT(run.accuracy.static_points, 1000u);
  EXPECT_GT(run.accuracy.dynamic_points, 10u);  // the moving car and the walker
  EXPECT_GT(run.accuracy.staticAccuracy(), 0.5);
}

// The former definition (cell rule, 2.5-120 m, classes 0 and 1 left out)
// gives what countPointAccuracy gives: the published tables stay comparable.
TEST_F(Runners, FormerDefinitionGivesTheFormerFigures) {
  const eval::MapVariant v = eval::parseMapVariant("ndt-om");
  eval::RunSettings settings;
  settings.scoring.ground_truth = {2.5, 120.0, {0, 1}};
  settings.scoring.benchmark_rule = false;
  const eval::DynamicRun run = eval::runDynamicEvaluation(path("tiny/sequences/00"), v, settings);
  EXPECT_FALSE(run.benchmark_measured);
  const auto source = io::openScanSource(path("tiny/sequences/00"));
  auto map = eval::makeMap(v, settings.resolution_m, 1);
  for (size_t i = 0; i < source->size(); ++i) {
    const io::Scan s = source->read(i);
    eval::insertScan(*map, s.points, s.labels, s.origin);
  }
  eval::AccuracyCounts former;
  for (size_t i = 0; i < source->size(); ++i) {
    const io::Scan s = source->read(i);
    former += eval::countPointAccuracy(*map, s.points, s.labels, s.origin);
  }
  EXPECT_EQ(run.accuracy.static_points, former.static_points);
  EXPECT_EQ(run.accuracy.static_kept, former.static_kept);
  EXPECT_EQ(run.accuracy.dynamic_points, former.dynamic_points);
  EXPECT_EQ(run.accuracy.dynamic_removed, former.dynamic_removed);
}

// The ground truth is a subset of the input, so the benchmark's rule keeps
// every point the cell rule keeps, and perhaps more.
TEST_F(Runners, BenchmarkRuleKeepsWhatTheCellRuleKeeps) {
  const eval::DynamicRun run =
      eval::runDynamicEvaluation(path("tiny/sequences/00"), eval::parseMapVariant("c-ndt-om"), eval::RunSettings{});
  ASSERT_TRUE(run.benchmark_measured);
  EXPECT_EQ(run.benchmark.static_points, run.accuracy.static_points);
  EXPECT_GE(run.benchmark.static_kept, run.accuracy.static_kept);
  EXPECT_LE(run.benchmark.dynamic_removed, run.accuracy.dynamic_removed);
  EXPECT_GT(run.output_points, run.accuracy.static_kept / 2);
  ASSERT_FALSE(run.objects.empty());
  size_t points = 0, removed = 0;
  for (const auto& o : run.objects) {
    points += o.points;
    removed += o.removed_cell;
    EXPECT_LE(o.removed_benchmark, o.removed_cell);
  }
  EXPECT_EQ(points, run.accuracy.dynamic_points);
  EXPECT_EQ(removed, run.accuracy.dynamic_removed);
  EXPECT_TRUE(run.mask_folder.empty());
}

// kitti-raw-0005: the camera-view mask beside velodyne/ is found and
// restricts the ground truth; the objects are the KITTI tracks (+1).
TEST_F(Runners, RealSequenceIsScoredInsideItsMask) {
  const std::string raw = dataPath("kitti-raw-0005/sequences/00");
  eval::RunSettings settings;
  settings.scans.last = 1;
  settings.threads = 2;
  const eval::MapVariant v = eval::parseMapVariant("ndt-om");
  const eval::DynamicRun masked = eval::runDynamicEvaluation(raw, v, settings);
  EXPECT_EQ(masked.mask_folder, raw + "/fov_mask");
  settings.scoring.mask = eval::ScoringSettings::Mask::Off;
  const eval::DynamicRun full = eval::runDynamicEvaluation(raw, v, settings);
  EXPECT_TRUE(full.mask_folder.empty());
  EXPECT_EQ(masked.density.occupied_cells, full.density.occupied_cells);  // the map is the same
  EXPECT_GT(full.accuracy.static_points, 3 * masked.accuracy.static_points);
  EXPECT_GT(masked.accuracy.static_points, 10000u);
  EXPECT_GT(masked.accuracy.dynamic_points, 1000u);
  std::vector<uint16_t> instances;
  for (const auto& o : masked.objects) instances.push_back(static_cast<uint16_t>(o.label >> 16));
  EXPECT_EQ(instances, (std::vector<uint16_t>{1, 2, 3}));  // van, cyclist, pedestrian
}

TEST_F(Runners, ClusteredModeWithoutClusteringIsNdtOm) {
  eval::RunSettings settings;
  const auto a = eval::runDynamicEvaluation(path("tiny/sequences/00"), eval::parseMapVariant("ndt-om"), settings);
  const auto b =
      eval::runDynamicEvaluation(path("tiny/sequences/00"), eval::parseMapVariant("c-ndt-om+no-clustering"), settings);
  EXPECT_EQ(a.density.occupied_cells, b.density.occupied_cells);
  EXPECT_EQ(a.density.dynamic_cells, b.density.dynamic_cells);
  EXPECT_EQ(a.accuracy.static_kept, b.accuracy.static_kept);
  EXPECT_EQ(a.accuracy.dynamic_removed, b.accuracy.dynamic_removed);
}

TEST_F(Runners, ScanSelection) {
  eval::ScanSelection s;
  s.first = 2;
  s.last = 100;
  s.step = 3;
  EXPECT_EQ(s.positions(10), (std::vector<size_t>{2, 5, 8}));
  s.first = 10;
  EXPECT_THROW(s.positions(10), std::invalid_argument);
  eval::RunSettings settings;
  settings.scans.last = 3;
  settings.accuracy = false;
  const auto run =
      eval::runDynamicEvaluation(path("tiny/sequences/00"), eval::parseMapVariant("ndt-om"), settings);
  EXPECT_EQ(run.scans, 4u);
  EXPECT_DOUBLE_EQ(run.density.density(), static_cast<double>(run.density.dynamic_cells) / 4.0);
  EXPECT_FALSE(run.accuracy_measured);
}

TEST_F(Runners, LifelongRunCoversEveryScanOfTheUpdate) {
  eval::RunSettings settings;
  const auto run = eval::runLifelongEvaluation(path("lifelong/sequences/00"), path("lifelong/sequences/01"),
                                               eval::parseMapVariant("c-ndt-om"), settings);
  EXPECT_EQ(run.scans_before, 6u);
  EXPECT_EQ(run.scans_after, 6u);
  ASSERT_EQ(run.curve.size(), 6u);
  EXPECT_FALSE(run.departed.empty());
  EXPECT_FALSE(run.staying.empty());
  for (const auto& d : run.departed) EXPECT_EQ(d.residual.size(), 6u);
  size_t before = 0;
  for (const auto& st : run.staying) before += st.initial_cells;
  EXPECT_GT(before, 0u);
}

TEST_F(Runners, MissingLabelsOrGroundTruthAreInputErrors) {
  eval::RunSettings settings;
  // The first traversal has no ground truth of departures: it cannot be the update.
  EXPECT_NO_THROW(eval::runLifelongEvaluation(path("lifelong/sequences/01"), path("lifelong/sequences/00"),
                                              eval::parseMapVariant("ndt-om"), settings));
  EXPECT_THROW(eval::runLifelongEvaluation(path("tiny/sequences/00"), path("tiny/nowhere"),
                                           eval::parseMapVariant("ndt-om"), settings),
               InputError);
  // A real SemanticKITTI scan: labels, but no ground truth of what left.
  const std::string real = dataPath("semantickitti/sequences/07");
  if (!std::filesystem::exists(real)) GTEST_SKIP() << real << " is not there";
  settings.identity_pose = true;
  try {
    eval::runLifelongEvaluation(path("tiny/sequences/00"), real, eval::parseMapVariant("ndt-om"), settings);
    ADD_FAILURE() << "no error without objects.csv";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("objects.csv"), std::string::npos) << e.what();
  }
  // Unlabelled input cannot be evaluated.
  const std::string unlabelled = dir_->file("unlabelled");
  std::filesystem::create_directories(unlabelled + "/velodyne");
  std::filesystem::copy_file(path("tiny/sequences/00/velodyne/000000.bin"), unlabelled + "/velodyne/000000.bin");
  std::filesystem::copy_file(path("tiny/sequences/00/poses.txt"), unlabelled + "/poses.txt");
  try {
    eval::runDynamicEvaluation(unlabelled, eval::parseMapVariant("ndt-om"), settings);
    ADD_FAILURE() << "no error without labels";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no labels"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cndt::test
