// The pieces of NDT-MCL below the filter: planar poses, scan cells, the
// map's Gaussian grid, the score, simulated odometry, TUM files.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include "TempDir.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/localization/MapGaussianGrid.h"
#include "cndt_octomap/localization/NdtMcl.h"
#include "cndt_octomap/localization/Odometry.h"
#include "cndt_octomap/localization/Pose2.h"
#include "cndt_octomap/localization/ScanCells.h"
#include "cndt_octomap/localization/TumTrajectory.h"

namespace cndt::localization {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expectPoseNear(const Pose2& a, const Pose2& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(wrapAngle(a.yaw - b.yaw), 0.0, tol);
}

// ---- planar poses ------------------------------------------------------------

TEST(LocalizationPose2, ComposeAndBetweenAreInverse) {
  const Pose2 a{1.0, -2.0, 0.7}, b{3.0, 4.0, -2.9};
  expectPoseNear(compose(a, between(a, b)), b);
  expectPoseNear(between(a, compose(a, b)), b);
  // By hand: a quarter turn maps the increment's x onto the world's y.
  expectPoseNear(compose({0, 0, kPi / 2}, {1, 0, 0}), {0, 1, kPi / 2});
}

TEST(LocalizationPose2, AnglesWrapIntoMinusPiToPi) {
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.5 - 4 * kPi), -0.5, 1e-12);
}

TEST(LocalizationPose2, A3dPoseSplitsIntoPlanarPartAndAttitude) {
  const Pose2 p{5.0, -1.0, 2.5};
  const Attitude a{1.7, 0.05, -0.03};
  const Eigen::Isometry3d T = toIsometry(p, a);
  expectPoseNear(planarPart(T), p);
  const Attitude back = attitudeOf(T);
  EXPECT_NEAR(back.z, a.z, 1e-12);
  EXPECT_NEAR(back.roll, a.roll, 1e-12);
  EXPECT_NEAR(back.pitch, a.pitch, 1e-12);
  // A yaw of the world leaves roll and pitch as they were.
  const Eigen::Isometry3d turned = Eigen::Isometry3d(Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ())) * T;
  EXPECT_NEAR(attitudeOf(turned).roll, a.roll, 1e-12);
  EXPECT_NEAR(attitudeOf(turned).pitch, a.pitch, 1e-12);
}

// ---- scan cells --------------------------------------------------------------

TEST(LocalizationScanCells, OneGaussianPerVoxelWithEnoughPoints) {
  ScanCellSettings s;
  s.resolution_m = 1.0;
  s.min_range_m = 0.0;
  // Voxel [5,6) x [0,1) x [0,1): four points; voxel [7,8) ...: two (too few).
  const std::vector<Eigen::Vector3d> pts{{5.1, 0.2, 0.5}, {5.9, 0.2, 0.5}, {5.5, 0.8, 0.5}, {5.5, 0.4, 0.9},
                                         {7.2, 0.1, 0.1}, {7.3, 0.1, 0.1}};
  const std::vector<ScanCell> cells = computeScanCells(pts, s);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].points, 4u);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) mean += pts[i];
  mean /= 4.0;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 4; ++i) cov += (pts[i] - mean) * (pts[i] - mean).transpose();
  cov /= 3.0;  // sample covariance
  EXPECT_LT((cells[0].gaussian.mean - mean).norm(), 1e-12);
  EXPECT_LT((cells[0].gaussian.covariance - cov).norm(), 1e-12);  // well conditioned: nothing raised
}

TEST(LocalizationScanCells, FlatCellsAreRegularisedAndTheOrderIsFixed) {
  ScanCellSettings s;
  s.resolution_m = 0.6;
  s.min_range_m = 2.5;
  s.max_range_m = 30.0;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 4000; ++i) pts.emplace_back(u(rng), u(rng), -1.73);  // a flat ground
  pts.emplace_back(0.5, 0.5, 0.0);   // closer than min range
  pts.emplace_back(40.0, 0.0, 0.0);  // farther than max range
  pts.emplace_back(std::nan(""), 1.0, 1.0);
  const std::vector<ScanCell> cells = computeScanCells(pts, s);
  ASSERT_GT(cells.size(), 100u);
  for (const ScanCell& c : cells) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(c.gaussian.covariance);
    EXPECT_GE(es.eigenvalues()(0), es.eigenvalues()(2) / s.eigenvalue_ratio * (1 - 1e-9));
    EXPECT_NEAR(c.gaussian.mean.z(), -1.73, 1e-9);
    EXPECT_LE(c.gaussian.mean.head<2>().norm(), 30.0);
  }
  std::shuffle(pts.begin(), pts.end(), rng);
  const std::vector<ScanCell> again = computeScanCells(pts, s);
  ASSERT_EQ(again.size(), cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    EXPECT_EQ(again[i].points, cells[i].points);
    EXPECT_LT((again[i].gaussian.mean - cells[i].gaussian.mean).norm(), 1e-9);
  }
}

// ---- the map's Gaussians -----------------------------------------------------

// A wall and a floor seen from the origin, built in NDT-OM mode.
ClusteredNdtOcTree wallAndFloorMap() {
  ClusteredNdtOcTree tree(0.6);
  tree.setUpdateMode(UpdateMode::NdtOm);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-6.0f, 6.0f), h(0.0f, 3.0f);
  for (int scan = 0; scan < 3; ++scan) {
    octomap::Pointcloud cloud;
    for (int i = 0; i < 6000; ++i) cloud.push_back(8.0f, u(rng), h(rng));           // wall at x = 8
    for (int i = 0; i < 6000; ++i) cloud.push_back(u(rng) + 2.0f, u(rng), -1.7f);   // floor
    tree.insertPointCloud(cloud, octomap::point3d(0, 0, 0));
  }
  return tree;
}

TEST(LocalizationMapGaussianGrid, HoldsTheOccupiedCellsWithAGaussian) {
  const ClusteredNdtOcTree tree = wallAndFloorMap();
  const ClusteredNdtOcTree copy(tree);
  const MapGaussianGrid grid(tree);
  size_t expected = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!it->hasGaussian() || !tree.isNodeOccupied(*it)) continue;
    ++expected;
    const octomap::point3d c = it.getCoordinate();
    const Gaussian* g = grid.find(Eigen::Vector3d(c.x(), c.y(), c.z()));
    ASSERT_NE(g, nullptr);
    EXPECT_LT((g->mean - it->getMean()).norm(), 1e-12);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(g->covariance);
    EXPECT_GE(es.eigenvalues()(0), es.eigenvalues()(2) / tree.getSensorModel().eigenvalue_ratio * (1 - 1e-6));
    // The compact copy the filter reads says the same.
    const auto* compact = grid.findCompact(Eigen::Vector3d(c.x(), c.y(), c.z()));
    ASSERT_NE(compact, nullptr);
    EXPECT_NEAR(compact->mean[0], g->mean.x(), 1e-5);
    EXPECT_NEAR(compact->covariance[5], g->covariance(2, 2), 1e-7);
  }
  EXPECT_GT(expected, 100u);
  EXPECT_EQ(grid.size(), expected);
  EXPECT_EQ(grid.resolution(), 0.6);
  EXPECT_EQ(grid.find(Eigen::Vector3d(2.0, 0.0, 1.0)), nullptr);  // free space
  EXPECT_EQ(grid.find(Eigen::Vector3d(1e9, 0.0, 0.0)), nullptr);  // outside the key space
  EXPECT_EQ(grid.find(Eigen::Vector3d(std::nan(""), 0.0, 0.0)), nullptr);
  EXPECT_TRUE(tree == copy);  // the map was only read
}

TEST(LocalizationMapGaussianGrid, CellsAreFoundByTheVoxelOfAnyPointInThem) {
  Gaussian a, b;
  a.mean = Eigen::Vector3d(0.1, 0.1, 0.1);
  b.mean = Eigen::Vector3d(-0.1, 0.1, 0.1);  // the voxel below 0 in x
  const MapGaussianGrid grid(0.5, {a, b});
  EXPECT_EQ(grid.size(), 2u);
  EXPECT_EQ(grid.find(Eigen::Vector3d(0.49, 0.0, 0.3))->mean, a.mean);
  EXPECT_EQ(grid.find(Eigen::Vector3d(-0.49, 0.0, 0.3))->mean, b.mean);
  EXPECT_EQ(grid.find(Eigen::Vector3d(0.5, 0.0, 0.3)), nullptr);
  EXPECT_EQ(grid.find(Eigen::Vector3d(-0.51, 0.0, 0.3)), nullptr);
}

// ---- the score -----------------------------------------------------------------

TEST(NdtMclScore, MatchesTheFormulaByHand) {
  // One map cell, one scan cell: w = 1 + c + (1 - c) exp(-d2 l / 2) with
  // l = d^T (Sigma_m + R Sigma_n R^T)^-1 d.
  Gaussian m;
  m.mean = Eigen::Vector3d(10.2, 0.3, 0.3);
  m.covariance = Eigen::Vector3d(0.04, 0.01, 0.02).asDiagonal();
  const MapGaussianGrid grid(1.0, {m});
  ScanCell n;
  n.gaussian.mean = Eigen::Vector3d(0.3, -10.4, 0.5);  // a quarter turn takes it to (10.4, 0.3, 0.5)
  n.gaussian.covariance = Eigen::Vector3d(0.01, 0.05, 0.02).asDiagonal();
  n.points = 10;
  const Eigen::Isometry3d T(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  // R Sigma_n R^T swaps the x and y variances: (0.05, 0.01, 0.02).
  const Eigen::Vector3d d = m.mean - Eigen::Vector3d(10.4, 0.3, 0.5);
  const double l = d.x() * d.x() / 0.09 + d.y() * d.y() / 0.02 + d.z() * d.z() / 0.04;
  size_t matched = 0;
  const double w = ndtMclScore(grid, {n}, T, 0.1, 0.05, &matched);
  EXPECT_EQ(matched, 1u);
  EXPECT_NEAR(w, 1.0 + 0.1 + 0.9 * std::exp(-0.05 * l / 2.0), 1e-12);
  // A scan cell that lands in no map cell adds nothing, not even c.
  EXPECT_DOUBLE_EQ(ndtMclScore(grid, {n}, Eigen::Isometry3d::Identity(), 0.1, 0.05, &matched), 1.0);
  EXPECT_EQ(matched, 0u);
}

// ---- simulated odometry -----------------------------------------------------------

std::vector<Eigen::Isometry3d> curvedPath() {
  std::vector<Eigen::Isometry3d> path;
  for (int k = 0; k < 50; ++k)
    path.push_back(toIsometry({10.0 * std::sin(0.02 * k), 10.0 * (1 - std::cos(0.02 * k)), 0.02 * k},
                              {1.7 + 0.01 * k, 0.01, -0.02}));
  return path;
}

TEST(LocalizationOdometry, WithoutNoiseItIsTheTruth) {
  const auto truth = curvedPath();
  const auto odometry = simulateOdometry(truth, OdometryNoise{0.0, 0.0, 0.0}, 1);
  ASSERT_EQ(odometry.size(), truth.size());
  for (size_t k = 0; k < truth.size(); ++k) EXPECT_LT((odometry[k].matrix() - truth[k].matrix()).norm(), 1e-9);
}

TEST(LocalizationOdometry, NoiseDriftsThePlaneOnlyAndDependsOnTheSeedOnly) {
  const auto truth = curvedPath();
  const OdometryNoise noise{0.1, 0.1, 0.01};
  const auto a = simulateOdometry(truth, noise, 5), b = simulateOdometry(truth, noise, 5),
             c = simulateOdometry(truth, noise, 6);
  EXPECT_LT((a[0].matrix() - truth[0].matrix()).norm(), 1e-12);  // starts at the truth
  double drift = 0.0;
  for (size_t k = 0; k < truth.size(); ++k) {
    EXPECT_EQ(a[k].matrix(), b[k].matrix());
    const Attitude t = attitudeOf(truth[k]), o = attitudeOf(a[k]);
    EXPECT_NEAR(o.z, t.z, 1e-9);
    EXPECT_NEAR(o.roll, t.roll, 1e-9);
    EXPECT_NEAR(o.pitch, t.pitch, 1e-9);
    drift = std::max(drift, (a[k].translation() - truth[k].translation()).norm());
  }
  EXPECT_GT(drift, 0.01);
  EXPECT_NE(a.back().matrix(), c.back().matrix());
  EXPECT_THROW(simulateOdometry(truth, OdometryNoise{-1.0, 0.0, 0.0}, 1), std::invalid_argument);
}

// ---- TUM files ----------------------------------------------------------------------

TEST(LocalizationTumTrajectory, RoundTripsAndNamesBadLines) {
  test::TempDir dir;
  std::vector<StampedPose> poses;
  for (int k = 0; k < 5; ++k)
    poses.push_back({0.1 * k, toIsometry({1.0 * k, -2.0, 0.3 * k}, {1.73, 0.01 * k, -0.02})});
  const std::string path = dir.file("traj.txt");
  writeTumTrajectory(path, poses, "a header\nof two lines");
  const std::vector<StampedPose> back = readTumTrajectory(path);
  ASSERT_EQ(back.size(), poses.size());
  for (size_t k = 0; k < poses.size(); ++k) {
    EXPECT_NEAR(back[k].time_s, poses[k].time_s, 1e-6);
    EXPECT_LT((back[k].pose.matrix() - poses[k].pose.matrix()).norm(), 1e-5);
  }
  {
    std::ofstream out(dir.file("bad.txt"));
    out << "# comment\n0 1 2 3 0 0 0 1\n0.1 1 2 3 0 0 1\n";
  }
  try {
    readTumTrajectory(dir.file("bad.txt"));
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    EXPECT_EQ(e.path(), dir.file("bad.txt"));
  }
  EXPECT_THROW(readTumTrajectory(dir.file("missing.txt")), InputError);
}

}  // namespace
}  // namespace cndt::localization
