#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <limits>

#include "IoTestSupport.h"
#include "TempDir.h"
#include "cndt_octomap/io/KittiFormat.h"

namespace cndt::io {
namespace {

using test::throwsInputError;

const std::string kScan0 = test::dataPath("semantickitti/sequences/00/velodyne/000000.bin");
const std::string kLabels0 = test::dataPath("semantickitti/sequences/00/labels/000000.label");

Eigen::Matrix4d pose(double yaw, double pitch, double roll, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = t;
  return T.matrix();
}

// --- .bin --------------------------------------------------------------------

TEST(KittiBin, ReadsRealScanWithOnePointPer16Bytes) {
  const auto points = readKittiBin(kScan0);
  EXPECT_EQ(points.size(), std::filesystem::file_size(kScan0) / 16);
  ASSERT_EQ(points.size(), 124668u);
  EXPECT_EQ(points[0], KittiPoint(52.89794158935547f, 0.02298973873257637f, 1.9979945421218872f, 0.07999999821186066f));
}

TEST(KittiBin, SizeNotMultipleOf16IsAnError) {
  test::TempDir dir;
  const auto path = dir.file("000000.bin");
  test::copyPrefix(kScan0, path, 16 * 1000 + 7);
  EXPECT_TRUE(throwsInputError([&] { readKittiBin(path); }, path, "not a multiple of 16"));
}

TEST(KittiBin, EmptyFileHasNoPoints) {
  test::TempDir dir;
  const auto path = dir.file("000000.bin");
  test::writeFile(path, "");
  EXPECT_TRUE(throwsInputError([&] { readKittiBin(path); }, path, "contains no points"));
}

TEST(KittiBin, MissingFileIsAnError) {
  test::TempDir dir;
  const auto path = dir.file("nope.bin");
  EXPECT_TRUE(throwsInputError([&] { readKittiBin(path); }, path, "does not exist"));
}

TEST(KittiBin, WriterRoundTripsExactly) {
  test::TempDir dir;
  const std::vector<KittiPoint> points = {{1.5f, -2.25f, 3.125f, 0.5f}, {1e-7f, 4e6f, -0.0f, 1.0f}};
  writeKittiBin(dir.file("a.bin"), points);
  EXPECT_EQ(std::filesystem::file_size(dir.file("a.bin")), 32u);
  EXPECT_EQ(readKittiBin(dir.file("a.bin")), points);
}

// --- .label ------------------------------------------------------------------

TEST(KittiLabels, ReadsRealLabelsMatchingTheirScan) {
  const auto labels = readKittiLabels(kLabels0, 124668);
  ASSERT_EQ(labels.size(), 124668u);
  size_t moving_motorcyclist = 0;
  for (uint32_t l : labels) moving_motorcyclist += (l & 0xFFFF) == 255;
  EXPECT_EQ(moving_motorcyclist, 88u);
}

TEST(KittiLabels, CountDifferentFromPointsIsAnError) {
  EXPECT_TRUE(throwsInputError([&] { readKittiLabels(kLabels0, 124667); }, "000000.label",
                               "holds 124668 labels but its scan has 124667 points"));
}

TEST(KittiLabels, OddSizeIsAnError) {
  test::TempDir dir;
  const auto path = dir.file("000000.label");
  test::copyPrefix(kLabels0, path, 4001);
  EXPECT_TRUE(throwsInputError([&] { readKittiLabels(path); }, path, "not a multiple of 4"));
}

TEST(KittiLabels, WriterRoundTripsExactly) {
  test::TempDir dir;
  const std::vector<uint32_t> labels = {0, 252, (7u << 16) | 10u, 0xFFFFFFFFu};
  writeKittiLabels(dir.file("a.label"), labels);
  EXPECT_EQ(readKittiLabels(dir.file("a.label"), 4), labels);
}

// --- poses.txt ---------------------------------------------------------------

TEST(KittiPoses, ReadsRowMajor3x4WithTrailingBlankLine) {
  test::TempDir dir;
  const auto path = dir.file("poses.txt");
  test::writeFile(path,
                   "1 0 0 0.5 0 1 0 -2 0 0 1 3e-1\n"
                   "0 -1 0 10 1 0 0 20 0 0 1 30\n"
                   "\n");
  const auto poses = readKittiPoses(path);
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0](0, 3), 0.5);
  EXPECT_EQ(poses[0](1, 3), -2.0);
  EXPECT_EQ(poses[0](2, 3), 0.3);
  EXPECT_EQ(poses[1](0, 1), -1.0);
  EXPECT_EQ(poses[1](1, 0), 1.0);
  EXPECT_EQ(poses[1].row(3), Eigen::RowVector4d(0, 0, 0, 1));
}

TEST(KittiPoses, LineWithElevenNumbersNamesItsLine) {
  test::TempDir dir;
  const auto path = dir.file("poses.txt");
  test::writeFile(path, "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1\n");
  EXPECT_TRUE(throwsInputError([&] { readKittiPoses(path); }, path, "line 2: holds 11 values, expected 12"));
}

TEST(KittiPoses, NonNumberAndNonFiniteValuesAreErrors) {
  test::TempDir dir;
  const auto path = dir.file("poses.txt");
  test::writeFile(path, "1 0 0 0 0 1 0 0 0 0 1 x\n");
  EXPECT_TRUE(throwsInputError([&] { readKittiPoses(path); }, path, "line 1: value \"x\" is not a number"));
  test::writeFile(path, "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 nan 0 1 0 0 0 0 1 0\n");
  EXPECT_TRUE(throwsInputError([&] { readKittiPoses(path); }, path, "line 2: value \"nan\" is not finite"));
}

TEST(KittiPoses, BlankLineBetweenPosesIsAnError) {
  test::TempDir dir;
  const auto path = dir.file("poses.txt");
  test::writeFile(path, "1 0 0 0 0 1 0 0 0 0 1 0\n\n1 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_TRUE(throwsInputError([&] { readKittiPoses(path); }, path, "line 2: blank line"));
}

TEST(KittiPoses, EmptyFileIsAnError) {
  test::TempDir dir;
  const auto path = dir.file("poses.txt");
  test::writeFile(path, "\n");
  EXPECT_TRUE(throwsInputError([&] { readKittiPoses(path); }, path, "contains no poses"));
}

TEST(KittiPoses, WriterKeepsNineDigitPrecision) {
  test::TempDir dir;
  const std::vector<Eigen::Matrix4d> poses = {pose(0.3, -0.1, 0.05, {123.456789012, -0.000123456789, 7.0}),
                                              pose(-2.9, 0.2, 0.0, {1e5 / 3.0, 2.0 / 3.0, -1.0 / 7.0})};
  writeKittiPoses(dir.file("poses.txt"), poses);
  const auto back = readKittiPoses(dir.file("poses.txt"));
  ASSERT_EQ(back.size(), 2u);
  for (size_t i = 0; i < 2; ++i)
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(back[i](r, c), poses[i](r, c), 1e-9 * std::max(1.0, std::abs(poses[i](r, c))));
}

TEST(KittiPoses, WriterRefusesNonFinitePoses) {
  test::TempDir dir;
  Eigen::Matrix4d bad = Eigen::Matrix4d::Identity();
  bad(0, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(writeKittiPoses(dir.file("poses.txt"), {bad}), FileError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("poses.txt")));
}

// --- calib.txt ---------------------------------------------------------------

const char* const kCalib =
    "P0: 7.188560000000e+02 0.000000000000e+00 6.071928000000e+02 0.000000000000e+00 0.000000000000e+00 "
    "7.188560000000e+02 1.852157000000e+02 0.000000000000e+00 0.000000000000e+00 0.000000000000e+00 "
    "1.000000000000e+00 0.000000000000e+00\n"
    "P1: 7.188560000000e+02 0 6.071928000000e+02 -3.861448000000e+02 0 7.188560000000e+02 "
    "1.852157000000e+02 0 0 0 1 0\n"
    "R0_rect: 1 0 0 0 1 0 0 0 1\n"
    "Tr: 4.276802385584e-04 -9.999672484946e-01 -8.084491683471e-03 -1.198459927713e-02 "
    "-7.210626507497e-03 8.081198471645e-03 -9.999413164504e-01 -5.403984729748e-02 "
    "9.999738645903e-01 4.859485810390e-04 -7.206933692422e-03 -2.921968648686e-01\n";

TEST(KittiCalib, ReadsTrAndProjectionsIgnoringOtherEntries) {
  test::TempDir dir;
  const auto path = dir.file("calib.txt");
  test::writeFile(path, kCalib);
  const auto calib = readKittiCalib(path);
  ASSERT_EQ(calib.P.size(), 2u);
  EXPECT_EQ(calib.P[0](0, 0), 718.856);
  EXPECT_EQ(calib.P[1](0, 3), -386.1448);
  EXPECT_EQ(calib.Tr(0, 1), -9.999672484946e-01);
  EXPECT_EQ(calib.Tr(2, 3), -2.921968648686e-01);
  EXPECT_EQ(calib.Tr.row(3), Eigen::RowVector4d(0, 0, 0, 1));
}

TEST(KittiCalib, AcceptsTrVeloToCam) {
  test::TempDir dir;
  const auto path = dir.file("calib.txt");
  test::writeFile(path, "Tr_velo_to_cam: 0 -1 0 0.1 0 0 -1 0.2 1 0 0 0.3\n");
  const auto calib = readKittiCalib(path);
  EXPECT_EQ(calib.Tr(0, 1), -1.0);
  EXPECT_EQ(calib.Tr(2, 3), 0.3);
  EXPECT_TRUE(calib.P.empty());
}

TEST(KittiCalib, MissingTrIsAnError) {
  test::TempDir dir;
  const auto path = dir.file("calib.txt");
  test::writeFile(path, "P0: 1 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_TRUE(throwsInputError([&] { readKittiCalib(path); }, path, "has no \"Tr:\""));
}

TEST(KittiCalib, MalformedLinesNameTheirLine) {
  test::TempDir dir;
  const auto path = dir.file("calib.txt");
  test::writeFile(path, "P0: 1 0 0 0 0 1 0 0 0 0 1 0\nTr: 1 0 0 0 0 1 0 0 0 0 1\n");
  EXPECT_TRUE(throwsInputError([&] { readKittiCalib(path); }, path, "line 2: Tr holds 11 values"));
  test::writeFile(path, "this is not a calibration\n");
  EXPECT_TRUE(throwsInputError([&] { readKittiCalib(path); }, path, "line 1: expected \"NAME: numbers\""));
  test::writeFile(path, "R0_rect: 1 0 zero\n");
  EXPECT_TRUE(throwsInputError([&] { readKittiCalib(path); }, path, "line 1: value \"zero\" is not a number"));
  test::writeFile(path, "Tr: 0 0 0 0 0 0 0 0 0 0 0 0\n");
  EXPECT_TRUE(throwsInputError([&] { readKittiCalib(path); }, path, "not invertible"));
}

TEST(KittiCalib, WriterRoundTrips) {
  test::TempDir dir;
  KittiCalib calib;
  calib.Tr = pose(1.5, 0.01, -1.55, {0.27, -0.08, -0.12});
  calib.P.push_back(Eigen::Matrix<double, 3, 4>::Random());
  writeKittiCalib(dir.file("calib.txt"), calib);
  const auto back = readKittiCalib(dir.file("calib.txt"));
  EXPECT_TRUE(back.Tr.isApprox(calib.Tr, 1e-9));
  ASSERT_EQ(back.P.size(), 1u);
  EXPECT_TRUE(back.P[0].isApprox(calib.P[0], 1e-9));
}

// --- pose conversion and names ----------------------------------------------

TEST(KittiPoseConversion, LidarPoseIsTrInverseTimesPTimesTr) {
  const Eigen::Matrix4d Tr = pose(-1.5708, 0.0, -1.5708, {-0.012, -0.054, -0.292});
  const Eigen::Matrix4d P = pose(0.4, 0.02, -0.01, {3.0, -1.0, 12.0});
  const Eigen::Matrix4d T_lidar = lidarPoseFromCameraPose(P, Tr);
  // A point seen by the LiDAR, mapped to the world both ways.
  const Eigen::Vector4d p_lidar(5.0, -2.0, 0.7, 1.0);
  const Eigen::Vector4d via_camera = Tr.inverse() * (P * (Tr * p_lidar));
  EXPECT_TRUE((T_lidar * p_lidar).isApprox(via_camera, 1e-12));
  EXPECT_TRUE(cameraPoseFromLidarPose(T_lidar, Tr).isApprox(P, 1e-12));
  EXPECT_FALSE(T_lidar.isApprox(P, 1e-3));
}

TEST(KittiFrameName, PadsToSixDigits) {
  EXPECT_EQ(kittiFrameName(0), "000000");
  EXPECT_EQ(kittiFrameName(964), "000964");
  EXPECT_EQ(kittiFrameName(1234567), "1234567");
}

}  // namespace
}  // namespace cndt::io
