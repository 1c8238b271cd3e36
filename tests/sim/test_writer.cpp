// Writing scenarios as SemanticKITTI sequences, read back with the io
// module's readers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "FileBytes.h"
#include "TempDir.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/KittiFormat.h"
#include "cndt_octomap/io/Scan.h"
#include "cndt_octomap/sim/GroundTruth.h"
#include "cndt_octomap/sim/Scenario.h"

namespace cndt::sim {
namespace {

using cndt::test::readFile;

namespace fs = std::filesystem;

/// A small two-sequence scenario, quick to write.
Scenario smallLifelong(uint64_t seed) {
  Scenario sc = makeScenario("lifelong", seed, 4);
  sc.lidar.beams = 8;
  sc.lidar.azimuth_steps = 120;
  return sc;
}

TEST(SimWriter, SequencesReadBackThroughTheKittiReaders) {
  const test::TempDir dir;
  const Scenario sc = makeScenario("tiny", 12);
  std::vector<std::pair<size_t, size_t>> progress;
  writeScenario(sc, dir.path().string(), [&](size_t done, size_t total) { progress.emplace_back(done, total); });
  ASSERT_EQ(progress.size(), 10u);
  for (size_t i = 0; i < progress.size(); ++i) EXPECT_EQ(progress[i], std::make_pair(i + 1, size_t{10}));

  const std::string seq = sequenceDirectory(dir.path().string(), sc, 0);
  EXPECT_EQ(seq, dir.path().string() + "/sequences/00");
  const io::KittiCalib calib = io::readKittiCalib(seq + "/calib.txt");
  EXPECT_TRUE(calib.Tr.isApprox(sc.calibration.T_cam_velo, 1e-9));
  EXPECT_FALSE(calib.Tr.isApprox(Eigen::Matrix4d::Identity(), 1e-3));
  ASSERT_EQ(calib.P.size(), 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_TRUE(calib.P[i].isApprox(sc.calibration.P[i], 1e-9));
  // Tr turns LiDAR axes (x forward, z up) into camera axes (z forward, y down).
  EXPECT_GT(calib.Tr(2, 0), 0.99);
  EXPECT_LT(calib.Tr(1, 2), -0.99);

  const auto poses = io::readKittiPoses(seq + "/poses.txt");
  ASSERT_EQ(poses.size(), 10u);
  for (size_t k = 0; k < 10; ++k) {
    const SimulatedScan scan = simulateScan(sc, 0, k);
    const std::string name = io::kittiFrameName(k);
    const auto points = io::readKittiBin(seq + "/velodyne/" + name + ".bin");
    const auto labels = io::readKittiLabels(seq + "/labels/" + name + ".label", static_cast<long long>(points.size()));
    ASSERT_EQ(points.size(), scan.points.size());
    for (size_t i = 0; i < points.size(); ++i) ASSERT_EQ(points[i], scan.points[i]);
    EXPECT_EQ(labels, scan.labels);
    const Eigen::Matrix4d T = io::lidarPoseFromCameraPose(poses[k], calib.Tr);
    EXPECT_LT((T - scan.T_world_sensor.matrix()).cwiseAbs().maxCoeff(), 1e-8) << "scan " << k;
  }
  std::ifstream times(seq + "/times.txt");
  size_t lines = 0;
  for (std::string line; std::getline(times, line);) ++lines;
  EXPECT_EQ(lines, 10u);

  // The map converter's way in: the folder opens as a labelled scan source.
  const auto source = io::openScanSource(seq);
  ASSERT_EQ(source->size(), 10u);
  EXPECT_TRUE(source->hasLabels());
  const io::Scan first = source->read(0);
  EXPECT_EQ(first.points.size(), simulateScan(sc, 0, 0).points.size());
  EXPECT_TRUE(first.T_world_sensor.isApprox(simulateScan(sc, 0, 0).T_world_sensor, 1e-8));

  const GroundTruth truth = readGroundTruth(seq);
  EXPECT_EQ(truth.objects.size(), groundTruth(sc, 0).objects.size());
  EXPECT_EQ(truth.boxes.size(), groundTruth(sc, 0).boxes.size());
}

TEST(SimWriter, TraversalsShareOneWorldFrame) {
  const test::TempDir dir;
  const Scenario sc = smallLifelong(3);
  writeScenario(sc, dir.path().string());
  for (size_t t = 0; t < 2; ++t) {
    const std::string seq = sequenceDirectory(dir.path().string(), sc, t);
    const auto poses = io::readKittiPoses(seq + "/poses.txt");
    const auto calib = io::readKittiCalib(seq + "/calib.txt");
    ASSERT_EQ(poses.size(), 4u);
    // Not the identity at frame 0: each traversal starts where it is in the world.
    const Eigen::Matrix4d T0 = io::lidarPoseFromCameraPose(poses[0], calib.Tr);
    EXPECT_TRUE(T0.isApprox(sensorPoseAt(sc, t, 0.0).matrix(), 1e-9));
    EXPECT_TRUE(fs::exists(seq + "/objects.csv"));
    EXPECT_TRUE(fs::exists(seq + "/boxes.csv"));
  }
}

std::map<std::string, std::string> folderContents(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) files[fs::relative(e.path(), root).string()] = readFile(e.path());
  return files;
}

TEST(SimWriter, SameSeedGivesByteIdenticalFiles) {
  const test::TempDir a, b, c;
  writeScenario(smallLifelong(7), a.path().string());
  writeScenario(smallLifelong(7), b.path().string());
  writeScenario(smallLifelong(8), c.path().string());
  const auto fa = folderContents(a.path()), fb = folderContents(b.path()), fc = folderContents(c.path());
  ASSERT_GT(fa.size(), 20u);
  EXPECT_EQ(fa, fb);
  ASSERT_EQ(fa.size(), fc.size());
  size_t differing = 0;
  for (const auto& [name, content] : fa) differing += fc.at(name) != content ? 1 : 0;
  EXPECT_GT(differing, 10u);
}

TEST(SimWriter, RewritingWithFewerScansLeavesNoStaleFrames) {
  const test::TempDir dir;
  Scenario sc = makeScenario("tiny", 1, 6);
  writeScenario(sc, dir.path().string());
  sc = makeScenario("tiny", 1, 3);
  writeScenario(sc, dir.path().string());
  const std::string seq = sequenceDirectory(dir.path().string(), sc, 0);
  size_t bins = 0, labels = 0;
  for (const auto& e : fs::directory_iterator(seq + "/velodyne")) bins += e.path().extension() == ".bin";
  for (const auto& e : fs::directory_iterator(seq + "/labels")) labels += e.path().extension() == ".label";
  EXPECT_EQ(bins, 3u);
  EXPECT_EQ(labels, 3u);
  EXPECT_EQ(io::readKittiPoses(seq + "/poses.txt").size(), 3u);
}

TEST(SimWriter, UnwritableFolderIsAFileError) {
  const test::TempDir dir;
  std::ofstream(dir.file("blocker")) << "a file, not a folder";
  EXPECT_THROW(writeScenario(makeScenario("tiny", 1, 1), dir.file("blocker")), cndt::FileError);
}

}  // namespace
}  // namespace cndt::sim
