// The pose-error model: the poses a user is given for a sensor that truly
// was elsewhere, as odometry and SLAM make them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "FileBytes.h"
#include "TempDir.h"
#include "cndt_octomap/io/KittiFormat.h"
#include "cndt_octomap/sim/PoseError.h"
#include "cndt_octomap/sim/Scenario.h"

namespace cndt::sim {
namespace {

namespace fs = std::filesystem;
using cndt::test::readFile;

/// A straight drive along x at `step_m` per scan, sensor 1.7 m up.
std::vector<Eigen::Isometry3d> straightDrive(size_t scans, double step_m = 0.8) {
  std::vector<Eigen::Isometry3d> poses;
  for (size_t k = 0; k < scans; ++k) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(10.0 + step_m * static_cast<double>(k), -3.0, 1.7);
    poses.push_back(T);
  }
  return poses;
}

PoseErrorSettings ofKind(PoseErrorKind kind) {
  PoseErrorSettings s;
  s.kind = kind;
  return s;
}

double positionError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

bool samePoses(const std::vector<Eigen::Isometry3d>& a, const std::vector<Eigen::Isometry3d>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k)
    if (a[k].matrix() != b[k].matrix()) return false;
  return true;
}

/// Error statistics of one kind over seeds 0..seeds-1.
struct ErrorStats {
  double mean_final = 0.0, mean_mid = 0.0, mean_max = 0.0, worst_max = 0.0, mean_step = 0.0;
};
ErrorStats errorStats(const std::vector<Eigen::Isometry3d>& truth, const PoseErrorSettings& s, int seeds) {
  ErrorStats st;
  const size_t n = truth.size();
  for (int seed = 0; seed < seeds; ++seed) {
    const auto r = reportedSensorPoses(truth, s, static_cast<uint64_t>(seed));
    double worst = 0.0;
    for (size_t k = 0; k < n; ++k) worst = std::max(worst, positionError(r[k], truth[k]));
    double step = 0.0;
    for (size_t k = 1; k < n; ++k)
      step += ((r[k - 1].inverse() * r[k]).translation() - (truth[k - 1].inverse() * truth[k]).translation()).norm();
    st.mean_final += positionError(r[n - 1], truth[n - 1]) / seeds;
    st.mean_mid += positionError(r[n / 2], truth[n / 2]) / seeds;
    st.mean_max += worst / seeds;
    st.worst_max = std::max(st.worst_max, worst);
    st.mean_step += step / static_cast<double>(n - 1) / seeds;
  }
  return st;
}

TEST(PoseError, KindNamesRoundTrip) {
  for (PoseErrorKind k : {PoseErrorKind::None, PoseErrorKind::Slam, PoseErrorKind::Odometry})
    EXPECT_EQ(parsePoseErrorKind(poseErrorKindName(k)), k);
  EXPECT_THROW(parsePoseErrorKind("gps"), std::invalid_argument);
}

TEST(PoseError, NoneReturnsTheTruePosesExactly) {
  const auto truth = straightDrive(30);
  EXPECT_TRUE(samePoses(reportedSensorPoses(truth, ofKind(PoseErrorKind::None), 7), truth));
  EXPECT_TRUE(reportedSensorPoses({}, ofKind(PoseErrorKind::Slam), 7).empty());
}

TEST(PoseError, DeterministicPerSeedAndDifferentAcrossSeeds) {
  const auto truth = straightDrive(40);
  for (PoseErrorKind k : {PoseErrorKind::Slam, PoseErrorKind::Odometry}) {
    const auto a = reportedSensorPoses(truth, ofKind(k), 3);
    EXPECT_TRUE(samePoses(a, reportedSensorPoses(truth, ofKind(k), 3))) << poseErrorKindName(k);
    EXPECT_FALSE(samePoses(a, reportedSensorPoses(truth, ofKind(k), 4))) << poseErrorKindName(k);
    EXPECT_FALSE(samePoses(a, truth)) << poseErrorKindName(k);
  }
}

TEST(PoseError, FirstPoseExactAndPosesStayRigid) {
  auto truth = straightDrive(20);
  for (auto& T : truth) T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (PoseErrorKind k : {PoseErrorKind::Slam, PoseErrorKind::Odometry}) {
    const auto r = reportedSensorPoses(truth, ofKind(k), 11);
    ASSERT_EQ(r.size(), truth.size());
    EXPECT_EQ(r[0].matrix(), truth[0].matrix()) << poseErrorKindName(k);
    for (const auto& T : r) {
      EXPECT_LT((T.linear() * T.linear().transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
      EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-9);
    }
  }
}

TEST(PoseError, ScaleZeroGivesTheTruePosesAndScalesTheError) {
  const auto truth = straightDrive(60);
  for (PoseErrorKind k : {PoseErrorKind::Slam, PoseErrorKind::Odometry}) {
    PoseErrorSettings s = ofKind(k);
    s.scale = 0.0;
    const auto r = reportedSensorPoses(truth, s, 5);
    for (size_t i = 0; i < truth.size(); ++i) EXPECT_LT(positionError(r[i], truth[i]), 1e-9) << i;
    s.scale = 1.0;
    const double one = positionError(reportedSensorPoses(truth, s, 5).back(), truth.back());
    s.scale = 3.0;
    const double three = positionError(reportedSensorPoses(truth, s, 5).back(), truth.back());
    EXPECT_GT(three, 2.0 * one) << poseErrorKindName(k);
  }
}

TEST(PoseError, OneMagnitudeLeavesTheOtherComponentsAsTheyWere) {
  // Every step draws the same numbers whatever the settings: with the scale
  // error alone changed, the odometry's lateral error is the same.
  const auto truth = straightDrive(50);
  PoseErrorSettings a = ofKind(PoseErrorKind::Odometry), b = a;
  b.odometry.scale_error = 0.05;
  const auto ra = reportedSensorPoses(truth, a, 9), rb = reportedSensorPoses(truth, b, 9);
  EXPECT_GT(std::abs(rb.back().translation().x() - ra.back().translation().x()), 1.0);
  // The heading sequences agree, so the lateral offsets differ only by the
  // longer steps along the same headings.
  for (size_t k = 1; k < truth.size(); ++k)
    EXPECT_LT((ra[k].linear() - rb[k].linear()).norm(), 1e-12) << k;
}

TEST(PoseError, OdometryErrorGrowsWithDistance) {
  const auto truth = straightDrive(120);
  const ErrorStats st = errorStats(truth, ofKind(PoseErrorKind::Odometry), 20);
  EXPECT_GT(st.mean_final, 1.5 * st.mean_mid);
  // About 1 % of the 95 m driven (documented: 0.5-2 %).
  EXPECT_GT(st.mean_final, 0.5);
  EXPECT_LT(st.mean_final, 2.0);
  // A few cm per scan.
  EXPECT_GT(st.mean_step, 0.01);
  EXPECT_LT(st.mean_step, 0.06);
}

TEST(PoseError, SlamErrorMagnitudesOverAPresetDrive) {
  // The high-dynamic preset's 120 scans (95 m): documented 0.5-2 m at most,
  // a few cm from scan to scan.
  const Scenario sc = makeScenario("high-dynamic", 1, 120);
  const auto truth = groundTruthSensorPoses(sc, 0);
  ASSERT_EQ(truth.size(), 120u);
  const ErrorStats slam = errorStats(truth, ofKind(PoseErrorKind::Slam), 20);
  EXPECT_GT(slam.mean_max, 0.3);
  EXPECT_LT(slam.mean_max, 1.5);
  EXPECT_LT(slam.worst_max, 3.0);
  EXPECT_GT(slam.mean_step, 0.02);
  EXPECT_LT(slam.mean_step, 0.08);
  const ErrorStats odometry = errorStats(truth, ofKind(PoseErrorKind::Odometry), 20);
  EXPECT_GT(odometry.mean_final, 0.5);
  EXPECT_LT(odometry.mean_final, 2.0);
}

TEST(PoseError, SlamErrorStaysBoundedWhereOdometryDrifts) {
  // 800 m: odometry's error keeps growing (about 1 %), SLAM's does not.
  const auto truth = straightDrive(1000);
  const ErrorStats slam = errorStats(truth, ofKind(PoseErrorKind::Slam), 8);
  const ErrorStats odometry = errorStats(truth, ofKind(PoseErrorKind::Odometry), 8);
  EXPECT_GT(odometry.mean_final, 5.0);
  EXPECT_LT(slam.mean_max, 2.5);
  EXPECT_LT(slam.mean_final, 0.3 * odometry.mean_final);
}

TEST(PoseError, BadSettingsAreRefused) {
  const auto truth = straightDrive(5);
  PoseErrorSettings s = ofKind(PoseErrorKind::Slam);
  s.slam.bound_length_m = 0.0;
  EXPECT_THROW(reportedSensorPoses(truth, s, 1), std::invalid_argument);
  s = ofKind(PoseErrorKind::Odometry);
  s.odometry.along_sd_m = -0.1;
  EXPECT_THROW(reportedSensorPoses(truth, s, 1), std::invalid_argument);
  s = ofKind(PoseErrorKind::Odometry);
  s.scale = std::nan("");
  EXPECT_THROW(reportedSensorPoses(truth, s, 1), std::invalid_argument);
}

TEST(PoseError, ScenarioStreamIsItsOwn) {
  Scenario sc = makeScenario("tiny", 4);
  const auto truth = groundTruthSensorPoses(sc, 0);
  for (size_t k = 0; k < truth.size(); ++k)
    EXPECT_EQ(truth[k].matrix(), simulateScan(sc, 0, k).T_world_sensor.matrix()) << k;
  EXPECT_TRUE(samePoses(reportedSensorPoses(sc, 0), truth));
  const SimulatedScan before = simulateScan(sc, 0, 5);
  sc.pose_error.kind = PoseErrorKind::Slam;
  const auto reported = reportedSensorPoses(sc, 0);
  EXPECT_FALSE(samePoses(reported, truth));
  EXPECT_EQ(reported[0].matrix(), truth[0].matrix());
  // The sensor is where it truly is: the scan does not change.
  const SimulatedScan after = simulateScan(sc, 0, 5);
  EXPECT_TRUE(after.points == before.points);
  EXPECT_EQ(after.labels, before.labels);
  EXPECT_EQ(after.T_world_sensor.matrix(), before.T_world_sensor.matrix());
}

TEST(PoseError, WriterChangesOnlyThePoses) {
  const test::TempDir dir;
  Scenario sc = makeScenario("tiny", 2, 4);
  sc.lidar.beams = 8;
  sc.lidar.azimuth_steps = 90;
  const std::string clean = (dir.path() / "clean").string(), noisy = (dir.path() / "noisy").string();
  writeScenario(sc, clean);
  sc.pose_error.kind = PoseErrorKind::Odometry;
  writeScenario(sc, noisy);
  const std::string a = sequenceDirectory(clean, sc, 0), b = sequenceDirectory(noisy, sc, 0);
  for (size_t k = 0; k < 4; ++k) {
    const std::string name = io::kittiFrameName(k);
    EXPECT_EQ(readFile(a + "/velodyne/" + name + ".bin"), readFile(b + "/velodyne/" + name + ".bin")) << k;
    EXPECT_EQ(readFile(a + "/labels/" + name + ".label"), readFile(b + "/labels/" + name + ".label")) << k;
  }
  for (const char* f : {"calib.txt", "times.txt", "objects.csv", "boxes.csv"})
    EXPECT_EQ(readFile(a + "/" + f), readFile(b + "/" + f)) << f;
  EXPECT_FALSE(fs::exists(a + "/poses_groundtruth.txt"));
  ASSERT_TRUE(fs::exists(b + "/poses_groundtruth.txt"));
  EXPECT_EQ(readFile(b + "/poses_groundtruth.txt"), readFile(a + "/poses.txt"));
  EXPECT_NE(readFile(b + "/poses.txt"), readFile(a + "/poses.txt"));
  // poses.txt holds the reported poses, in the camera convention.
  const auto written = io::readKittiPoses(b + "/poses.txt");
  const auto reported = reportedSensorPoses(sc, 0);
  ASSERT_EQ(written.size(), reported.size());
  for (size_t k = 0; k < written.size(); ++k)
    EXPECT_LT((io::lidarPoseFromCameraPose(written[k], sc.calibration.T_cam_velo) - reported[k].matrix())
                  .cwiseAbs()
                  .maxCoeff(),
              1e-8)
        << k;
  // Written again without the error, the folder is as a clean one.
  sc.pose_error.kind = PoseErrorKind::None;
  writeScenario(sc, noisy);
  EXPECT_FALSE(fs::exists(b + "/poses_groundtruth.txt"));
  EXPECT_EQ(readFile(b + "/poses.txt"), readFile(a + "/poses.txt"));
  EXPECT_EQ(readFile(noisy + "/scenario.txt"), readFile(clean + "/scenario.txt"));
}

}  // namespace
}  // namespace cndt::sim
