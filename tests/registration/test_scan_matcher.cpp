// The scan matcher on a real KITTI scan: a map of the scan, and the same
// scan moved by a known offset, must be brought back onto it.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/io/Scan.h"
#include "cndt_octomap/registration/PoseRefiner.h"
#include "cndt_octomap/registration/ScanMatcher.h"

namespace cndt::registration {
namespace {

const char* const kSequence = CNDT_DATA_DIR "/semantickitti/sequences/00";

io::Scan frame(size_t i) {
  io::SourceOptions options;
  options.pose = io::SourceOptions::Pose::Identity;
  options.use_labels = false;
  return io::openScanSource(kSequence, options)->read(i);
}

// One map of frame 0 at 0.2 m for the whole suite (building it is the cost).
const ClusteredNdtOcTree& mapOfFrame0() {
  static const std::unique_ptr<ClusteredNdtOcTree> map = [] {
    auto m = std::make_unique<ClusteredNdtOcTree>(0.2);
    m->setUpdateMode(UpdateMode::NdtOm);
    m->setSensorModel(NdtSensorModel::kitti());
    const io::Scan scan = frame(0);
    m->insertPointCloud(scan.points, scan.origin);
    return m;
  }();
  return *map;
}

// A rotation about z by `yaw` about the sensor, then a translation.
Eigen::Isometry3d offset(double x, double y, double z, double yaw_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

double translationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}
double rotationErrorDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180.0 / M_PI;
}

struct Moved {
  octomap::Pointcloud points;
  Eigen::Vector3d origin;
};

Moved movedFrame0(const Eigen::Isometry3d& T) {
  const io::Scan scan = frame(0);
  Moved m{scan.points, T * Eigen::Vector3d(scan.origin.x(), scan.origin.y(), scan.origin.z())};
  moveRigidly(m.points, T);
  return m;
}

TEST(ScanMatcher, BringsAMovedScanBackOntoItsMap) {
  const ClusteredNdtOcTree& map = mapOfFrame0();
  const Eigen::Isometry3d P = offset(0.12, -0.08, 0.04, 0.6);
  const Moved scan = movedFrame0(P);
  const ScanMatchResult r = matchScan(map, scan.points, scan.origin, Eigen::Isometry3d::Identity(),
                                      ScanMatchSettings::forMap(map));
  ASSERT_TRUE(r.accepted);
  EXPECT_GT(r.matched_centroids, r.centroids / 2);
  // The correction undoes P: C P = identity, to a centimetre and a twentieth of a degree.
  const Eigen::Isometry3d residual = r.correction * P;
  EXPECT_LT(residual.translation().norm(), 0.01) << residual.translation().transpose();
  EXPECT_LT(Eigen::AngleAxisd(residual.linear()).angle() * 180.0 / M_PI, 0.05);
  EXPECT_NEAR(r.step_m, (P.inverse() * scan.origin - scan.origin).norm(), 0.01);
}

TEST(ScanMatcher, StartsFromTheInitialGuess) {
  // A guess near the answer converges to the same correction as none.
  const ClusteredNdtOcTree& map = mapOfFrame0();
  const Eigen::Isometry3d P = offset(-0.1, 0.1, 0.0, -0.4);
  const Moved scan = movedFrame0(P);
  const ScanMatchSettings s = ScanMatchSettings::forMap(map);
  const ScanMatchResult cold = matchScan(map, scan.points, scan.origin, Eigen::Isometry3d::Identity(), s);
  const ScanMatchResult warm = matchScan(map, scan.points, scan.origin, offset(0.09, -0.09, 0.0, 0.3), s);
  ASSERT_TRUE(cold.accepted && warm.accepted);
  EXPECT_LT(translationError(cold.correction, warm.correction), 0.005);
  EXPECT_LT(rotationErrorDeg(cold.correction, warm.correction), 0.02);
  EXPECT_LT(warm.step_m, cold.step_m);
}

TEST(ScanMatcher, SameCorrectionForAnyThreadCount) {
  const ClusteredNdtOcTree& map = mapOfFrame0();
  const Moved scan = movedFrame0(offset(0.05, 0.07, -0.02, 0.3));
  ScanMatchSettings s = ScanMatchSettings::forMap(map);
  s.threads = 1;
  const ScanMatchResult one = matchScan(map, scan.points, scan.origin, Eigen::Isometry3d::Identity(), s);
  for (unsigned threads : {2u, 3u}) {
    s.threads = threads;
    const ScanMatchResult many = matchScan(map, scan.points, scan.origin, Eigen::Isometry3d::Identity(), s);
    // Bit for bit: the sums run in fixed blocks, in order.
    EXPECT_TRUE(one.correction.matrix() == many.correction.matrix()) << threads << " threads";
    EXPECT_EQ(one.iterations, many.iterations);
    EXPECT_EQ(one.matched_centroids, many.matched_centroids);
  }
}

TEST(ScanMatcher, KeepsTheGuessWhenTheStepIsBeyondItsBounds) {
  const ClusteredNdtOcTree& map = mapOfFrame0();
  const Moved scan = movedFrame0(offset(0.12, 0.0, 0.0, 0.0));
  ScanMatchSettings s = ScanMatchSettings::forMap(map);
  s.max_step_m = 0.05;
  const Eigen::Isometry3d guess = offset(0.0, 0.0, 0.01, 0.0);
  const ScanMatchResult r = matchScan(map, scan.points, scan.origin, guess, s);
  EXPECT_FALSE(r.accepted);
  EXPECT_GT(r.step_m, 0.05);  // what it found is reported
  EXPECT_TRUE(r.correction.matrix() == guess.matrix());
}

TEST(ScanMatcher, AnEmptyMapOrAnEmptyScanLeavesTheGuess) {
  ClusteredNdtOcTree empty(0.2);
  const Moved scan = movedFrame0(Eigen::Isometry3d::Identity());
  const ScanMatchResult r = matchScan(empty, scan.points, scan.origin, offset(1, 2, 3, 4));
  EXPECT_FALSE(r.accepted);
  EXPECT_TRUE(r.correction.matrix() == offset(1, 2, 3, 4).matrix());
  const ScanMatchResult none =
      matchScan(mapOfFrame0(), octomap::Pointcloud(), scan.origin, Eigen::Isometry3d::Identity());
  EXPECT_FALSE(none.accepted);
  EXPECT_EQ(none.centroids, 0u);
}

TEST(ScanMatcher, SettingsOutOfRangeAreRefused) {
  const auto refused = [](auto change) {
    ScanMatchSettings s;
    change(s);
    EXPECT_THROW(s.validate(), std::invalid_argument);
  };
  refused([](ScanMatchSettings& s) { s.levels = 0; });
  refused([](ScanMatchSettings& s) { s.threads = 0; });
  refused([](ScanMatchSettings& s) { s.max_range_m = s.min_range_m; });
  refused([](ScanMatchSettings& s) { s.voxel_m = -1.0; });
  refused([](ScanMatchSettings& s) { s.fine_inflation_m = std::nan(""); });
  ScanMatchSettings bad;
  bad.iterations_per_level = 0;
  EXPECT_THROW(PoseRefiner{bad}, std::invalid_argument);
}

TEST(PoseRefiner, CarriesItsCorrectionToTheNextScan) {
  const ClusteredNdtOcTree& map = mapOfFrame0();
  const Eigen::Isometry3d P = offset(0.1, 0.05, 0.0, 0.5);
  PoseRefiner refiner(ScanMatchSettings::forMap(map));
  for (int scan_number = 0; scan_number < 2; ++scan_number) {
    Moved scan = movedFrame0(P);
    octomap::point3d origin(float(scan.origin.x()), float(scan.origin.y()), float(scan.origin.z()));
    Eigen::Isometry3d pose = P;
    const ScanCorrection c = refiner.refine(map, scan.points, origin, pose);
    ASSERT_TRUE(c.match.accepted);
    // The scan, its origin and its pose are moved back onto the map.
    EXPECT_LT((pose.translation()).norm(), 0.01);
    EXPECT_LT(Eigen::Vector3d(origin.x(), origin.y(), origin.z()).norm(), 0.01);
    // The second scan starts where the first ended: hardly a step left.
    if (scan_number == 1) {
      EXPECT_LT(c.match.step_m, 0.002);
    }
  }
  EXPECT_EQ(refiner.scansRefined(), 2u);
  EXPECT_EQ(refiner.scansRejected(), 0u);
}

}  // namespace
}  // namespace cndt::registration
