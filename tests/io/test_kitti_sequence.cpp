#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <limits>

#include "IoTestSupport.h"
#include "TempDir.h"
#include "cndt_octomap/io/KittiFormat.h"
#include "cndt_octomap/io/KittiSequence.h"
#include "cndt_octomap/io/Scan.h"

namespace cndt::io {
namespace {

namespace fs = std::filesystem;
using test::throwsInputError;

const std::string kSeq00 = test::dataPath("semantickitti/sequences/00");
const std::string kSeq07 = test::dataPath("semantickitti/sequences/07");
const std::string kTiny = test::dataPath("semantickitti-tiny/sequences/00");

SourceOptions identityPoses() {
  SourceOptions o;
  o.pose = SourceOptions::Pose::Identity;
  return o;
}

size_t countClass(const Scan& scan, uint16_t cls) {
  size_t n = 0;
  for (uint32_t l : scan.labels) n += (l & 0xFFFF) == cls;
  return n;
}

Eigen::Matrix4d pose(double yaw, double pitch, double roll, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = t;
  return T.matrix();
}

// A sequence folder in a TempDir: velodyne/ and labels/ created.
struct SequenceDir {
  test::TempDir dir;
  SequenceDir() {
    fs::create_directory(dir.path() / "velodyne");
    fs::create_directory(dir.path() / "labels");
  }
  std::string root() const { return dir.path().string(); }
  std::string bin(size_t i) const { return (dir.path() / "velodyne" / (kittiFrameName(i) + ".bin")).string(); }
  std::string label(size_t i) const { return (dir.path() / "labels" / (kittiFrameName(i) + ".label")).string(); }
  std::string poses() const { return dir.file("poses.txt"); }
  std::string calib() const { return dir.file("calib.txt"); }
};

// --- real data ---------------------------------------------------------------

TEST(KittiSequence, RealSequence00WithIdentityPoses) {
  const auto source = openScanSource(kSeq00, identityPoses());
  ASSERT_NE(dynamic_cast<KittiSequence*>(source.get()), nullptr);
  ASSERT_EQ(source->size(), 6u);
  EXPECT_TRUE(source->hasLabels());
  EXPECT_NE(source->describe().find("labels for 3 of them"), std::string::npos) << source->describe();

  const Scan scan = source->read(0);
  const auto bin_size = fs::file_size(kSeq00 + "/velodyne/000000.bin");
  EXPECT_EQ(scan.points.size(), bin_size / 16);
  EXPECT_EQ(scan.labels.size(), scan.points.size());
  EXPECT_EQ(scan.labels.size(), fs::file_size(kSeq00 + "/labels/000000.label") / 4);
  EXPECT_EQ(scan.skipped_nonfinite, 0u);
  EXPECT_EQ(scan.points[0].x(), 52.89794158935547f);
  EXPECT_EQ(scan.points[0].y(), 0.02298973873257637f);
  EXPECT_EQ(scan.points[0].z(), 1.9979945421218872f);
  EXPECT_EQ(scan.origin, octomap::point3d(0, 0, 0));
  EXPECT_TRUE(scan.T_world_sensor.matrix().isIdentity());
  EXPECT_EQ(countClass(scan, 255), 88u);  // moving-motorcyclist
  EXPECT_NE(scan.source.find("000000.bin"), std::string::npos);

  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(source->read(i).index, i);
  const Scan unlabelled = source->read(5);  // frames 3-5 have no label files
  EXPECT_TRUE(unlabelled.labels.empty());
  EXPECT_EQ(unlabelled.points.size(), 123924u);
  EXPECT_EQ(unlabelled.points[0].x(), 67.97630310058594f);
}

TEST(KittiSequence, RealSequenceWithoutPosesNeedsIdentity) {
  EXPECT_TRUE(throwsInputError([] { KittiSequence s(kSeq00); }, "poses.txt", "does not exist"));
}

TEST(KittiSequence, RealMovingCarFrameOfSequence07) {
  KittiSequence seq(kSeq07, identityPoses());
  ASSERT_EQ(seq.size(), 1u);
  const Scan scan = seq.read(0);
  EXPECT_EQ(scan.index, 964u);  // the frame number from the name, not the position
  EXPECT_EQ(scan.points.size(), 120485u);
  ASSERT_EQ(scan.labels.size(), 120485u);
  EXPECT_EQ(countClass(scan, 252), 1110u);  // moving-car
  EXPECT_EQ(scan.points[0].x(), 79.1373519897461f);
}

TEST(KittiSequence, RealTinyFrame) {
  KittiSequence seq(kTiny, identityPoses());
  ASSERT_EQ(seq.size(), 1u);
  EXPECT_TRUE(seq.hasLabels());
  const Scan scan = seq.read(0);
  ASSERT_EQ(scan.points.size(), 50u);
  ASSERT_EQ(scan.labels.size(), 50u);
  EXPECT_EQ(scan.labels[0], 50u);
  EXPECT_EQ(countClass(scan, 50), 25u);
  EXPECT_EQ(countClass(scan, 70), 17u);
  EXPECT_EQ(scan.points[0].x(), -5.788581371307373f);
  EXPECT_EQ(scan.points[0].y(), -19.15888023376465f);
}

TEST(KittiSequence, LabelsCanBeSwitchedOff) {
  SourceOptions o = identityPoses();
  o.use_labels = false;
  KittiSequence seq(kTiny, o);
  EXPECT_FALSE(seq.hasLabels());
  EXPECT_TRUE(seq.read(0).labels.empty());
  EXPECT_EQ(seq.read(0).points.size(), 50u);
}

// --- bad input ---------------------------------------------------------------

TEST(KittiSequence, MissingFolder) {
  test::TempDir dir;
  const auto path = dir.file("no-such-sequence");
  EXPECT_TRUE(throwsInputError([&] { KittiSequence s(path, identityPoses()); }, path, "is not a folder"));
}

TEST(KittiSequence, FolderWithoutVelodyneOrScans) {
  test::TempDir dir;
  EXPECT_TRUE(throwsInputError([&] { KittiSequence s(dir.path().string(), identityPoses()); }, dir.path().string(),
                               "has no velodyne/"));
  fs::create_directory(dir.path() / "velodyne");
  EXPECT_TRUE(throwsInputError([&] { KittiSequence s(dir.path().string(), identityPoses()); }, "velodyne",
                               "holds no .bin scans"));
}

TEST(KittiSequence, BinNotMultipleOf16) {
  SequenceDir seq;
  test::copyPrefix(kSeq00 + "/velodyne/000000.bin", seq.bin(0), 16 * 5000 + 9);
  KittiSequence source(seq.root(), identityPoses());
  EXPECT_TRUE(throwsInputError([&] { source.read(0); }, "000000.bin", "80009 bytes is not a multiple of 16"));
}

TEST(KittiSequence, LabelCountDifferentFromPoints) {
  SequenceDir seq;
  test::copyPrefix(kSeq00 + "/velodyne/000000.bin", seq.bin(0), 16 * 1000);
  test::copyPrefix(kSeq00 + "/labels/000000.label", seq.label(0), 4 * 999);
  KittiSequence source(seq.root(), identityPoses());
  EXPECT_TRUE(throwsInputError([&] { source.read(0); }, "000000.label",
                               "holds 999 labels but its scan has 1000 points"));
}

TEST(KittiSequence, NonFinitePointsAreSkippedAndCountedWithTheirLabels) {
  SequenceDir seq;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  writeKittiBin(seq.bin(0), {{1, 2, 3, 0}, {nan, 0, 0, 0}, {4, 5, 6, 0}, {0, -inf, 0, 0}, {7, 8, 9, 0}});
  writeKittiLabels(seq.label(0), {10, 11, 12, 13, 14});
  KittiSequence source(seq.root(), identityPoses());
  const Scan scan = source.read(0);
  EXPECT_EQ(scan.skipped_nonfinite, 2u);
  ASSERT_EQ(scan.points.size(), 3u);
  EXPECT_EQ(scan.points[1], octomap::point3d(4, 5, 6));
  EXPECT_EQ(scan.labels, (std::vector<uint32_t>{10, 12, 14}));
}

TEST(KittiSequence, EmptyScan) {
  SequenceDir seq;
  test::writeFile(seq.bin(0), "");
  KittiSequence source(seq.root(), identityPoses());
  EXPECT_TRUE(throwsInputError([&] { source.read(0); }, "000000.bin", "contains no points"));
}

TEST(KittiSequence, PosesShorterThanScans) {
  SequenceDir seq;
  for (size_t i = 0; i < 6; ++i) writeKittiBin(seq.bin(i), {{1, 2, 3, 0}});
  writeKittiPoses(seq.poses(), std::vector<Eigen::Matrix4d>(4, Eigen::Matrix4d::Identity()));
  EXPECT_TRUE(throwsInputError([&] { KittiSequence s(seq.root()); }, "poses.txt",
                               "has 4 poses but the sequence has 6 scans"));
}

TEST(KittiSequence, PosesLongerThanACompleteLookingSequenceAreRefused) {
  SequenceDir seq;
  for (size_t i = 0; i < 3; ++i) writeKittiBin(seq.bin(i), {{1, 2, 3, 0}});
  writeKittiPoses(seq.poses(), std::vector<Eigen::Matrix4d>(5, Eigen::Matrix4d::Identity()));
  EXPECT_TRUE(throwsInputError([&] { KittiSequence s(seq.root()); }, "poses.txt",
                               "has 5 poses but " + seq.root() + "/velodyne has 3 scans (000000.bin to 000002.bin)"));
  // Told that velodyne/ holds the first scans of a longer sequence.
  SourceOptions partial;
  partial.partial_sequence = true;
  KittiSequence first_scans(seq.root(), partial);
  EXPECT_EQ(first_scans.size(), 3u);
  // A gap shows a partial copy by itself.
  std::filesystem::remove(seq.bin(1));
  EXPECT_EQ(KittiSequence(seq.root()).size(), 2u);
  // Identity poses read no poses.txt.
  EXPECT_EQ(KittiSequence(seq.root(), identityPoses()).size(), 2u);
}

TEST(KittiSequence, MalformedCalib) {
  SequenceDir seq;
  writeKittiBin(seq.bin(0), {{1, 2, 3, 0}});
  writeKittiPoses(seq.poses(), {Eigen::Matrix4d::Identity()});
  test::writeFile(seq.calib(), "P0: 1 0 0 0 0 1 0 0 0 0 1 0\nTr: 1 0 0 0 0 1 0 0 0 0\n");
  EXPECT_TRUE(throwsInputError([&] { KittiSequence s(seq.root()); }, "calib.txt", "line 2: Tr holds 10 values"));
}

TEST(KittiSequence, MissingPosesIsAnErrorUnlessIdentity) {
  SequenceDir seq;
  writeKittiBin(seq.bin(0), {{1, 2, 3, 0}});
  EXPECT_TRUE(throwsInputError([&] { KittiSequence s(seq.root()); }, "poses.txt", "does not exist"));
  KittiSequence identity(seq.root(), identityPoses());
  EXPECT_EQ(identity.read(0).points[0], octomap::point3d(1, 2, 3));
}

// --- poses -------------------------------------------------------------------

TEST(KittiSequence, WithoutCalibTheCameraPoseIsTheLidarPose) {
  SequenceDir seq;
  writeKittiBin(seq.bin(0), {{1, 0, 0, 0}});
  const Eigen::Matrix4d P = pose(0.5, 0, 0, {10, 20, 30});
  writeKittiPoses(seq.poses(), {P});
  KittiSequence source(seq.root());
  EXPECT_NE(source.describe().find("no calib.txt, so Tr = identity"), std::string::npos) << source.describe();
  EXPECT_TRUE(source.lidarPose(0).isApprox(P, 1e-9));
  const Scan scan = source.read(0);
  EXPECT_NEAR(scan.points[0].x(), 10 + std::cos(0.5), 1e-5);
  EXPECT_NEAR(scan.points[0].y(), 20 + std::sin(0.5), 1e-5);
  EXPECT_EQ(scan.origin, octomap::point3d(10, 20, 30));
}

TEST(KittiSequence, FrameNumbersPickTheirPoseLine) {
  SequenceDir seq;
  writeKittiBin(seq.bin(2), {{0, 0, 0, 0}});  // only frame 2 is present
  writeKittiPoses(seq.poses(), {pose(0, 0, 0, {0, 0, 0}), pose(0, 0, 0, {1, 0, 0}), pose(0, 0, 0, {2, 0, 0})});
  KittiSequence source(seq.root());
  ASSERT_EQ(source.size(), 1u);
  const Scan scan = source.read(0);
  EXPECT_EQ(scan.index, 2u);
  EXPECT_EQ(scan.origin, octomap::point3d(2, 0, 0));

  writeKittiPoses(seq.poses(), {pose(0, 0, 0, {0, 0, 0}), pose(0, 0, 0, {1, 0, 0})});
  EXPECT_TRUE(throwsInputError([&] { KittiSequence s(seq.root()); }, "poses.txt", "000002.bin needs line 3"));
}

// Written with the writers, read back through openScanSource: the LiDAR pose
// must come back through inverse(Tr) * P * Tr with a non-identity Tr.
TEST(KittiSequence, RoundTripThroughWritersAndOpenScanSource) {
  SequenceDir seq;
  KittiCalib calib;
  calib.Tr = pose(-1.5708, 0.0, -1.5708, {-0.012, -0.054, -0.292});  // KITTI-like velodyne->camera
  calib.P.push_back(Eigen::Matrix<double, 3, 4>::Identity());
  std::vector<Eigen::Matrix4d> lidar = {pose(0, 0, 0, {0, 0, 0}), pose(0.3, 0.02, -0.01, {0.7, 0.1, 0.0}),
                                        pose(0.6, -0.03, 0.02, {1.4, 0.4, 0.05})};
  std::vector<Eigen::Matrix4d> camera;
  for (const auto& T : lidar) camera.push_back(cameraPoseFromLidarPose(T, calib.Tr));
  writeKittiCalib(seq.calib(), calib);
  writeKittiPoses(seq.poses(), camera);
  const std::vector<KittiPoint> points = {{5, 0, 0, 0.1f}, {0, 5, 0, 0.2f}, {0, 0, 5, 0.3f}, {-3, 2, -1, 0.4f}};
  for (size_t i = 0; i < 3; ++i) {
    writeKittiBin(seq.bin(i), points);
    writeKittiLabels(seq.label(i), {40, 252, static_cast<uint32_t>(10 | (i << 16)), 0});
  }

  const auto source = openScanSource(seq.root());
  ASSERT_EQ(source->size(), 3u);
  EXPECT_TRUE(source->hasLabels());
  for (size_t i = 0; i < 3; ++i) {
    const Scan scan = source->read(i);
    EXPECT_TRUE(scan.T_world_sensor.matrix().isApprox(lidar[i], 1e-8)) << i;
    EXPECT_NEAR((Eigen::Vector3d(scan.origin.x(), scan.origin.y(), scan.origin.z()) - lidar[i].topRightCorner<3, 1>())
                    .norm(),
                0.0, 1e-6);
    ASSERT_EQ(scan.points.size(), points.size());
    for (size_t k = 0; k < points.size(); ++k) {
      const Eigen::Vector4d expected = lidar[i] * Eigen::Vector4d(points[k].x(), points[k].y(), points[k].z(), 1.0);
      EXPECT_NEAR(scan.points[k].x(), expected.x(), 1e-5);
      EXPECT_NEAR(scan.points[k].y(), expected.y(), 1e-5);
      EXPECT_NEAR(scan.points[k].z(), expected.z(), 1e-5);
    }
    EXPECT_EQ(scan.labels[2], static_cast<uint32_t>(10 | (i << 16)));
  }
  // The camera poses themselves are not the LiDAR poses: Tr mattered.
  EXPECT_FALSE(camera[1].isApprox(lidar[1], 1e-3));
}

}  // namespace
}  // namespace cndt::io
