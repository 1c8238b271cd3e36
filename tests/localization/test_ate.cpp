// The absolute trajectory error against hand-computed cases.
#include <gtest/gtest.h>

#include <cmath>

#include "cndt_octomap/localization/Ate.h"

namespace cndt::localization {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Points = std::vector<Eigen::Vector2d>;

TEST(LocalizationAte, IdenticalTrajectoriesHaveNoError) {
  const Points t{{0, 0}, {1, 0}, {2, 1}, {3, 3}};
  const AteResult r = computeAte(t, t);
  EXPECT_EQ(r.poses, 4u);
  EXPECT_DOUBLE_EQ(r.rmse_m, 0.0);
  EXPECT_NEAR(r.aligned_rmse_m, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.max_m, 0.0);
  EXPECT_EQ(r.lost, 0u);
  EXPECT_NEAR(r.alignment_yaw_rad, 0.0, 1e-12);
}

TEST(LocalizationAte, HandComputedErrors) {
  // Errors 0, 1, 2, 3 m along x: RMSE sqrt(14 / 4), mean 1.5, median
  // (1 + 2) / 2, max 3, one of four above 2 m.
  const Points truth{{0, 0}, {10, 0}, {20, 0}, {30, 5}};
  const Points estimate{{0, 0}, {11, 0}, {20, 2}, {27, 5}};
  const AteResult r = computeAte(estimate, truth);
  EXPECT_DOUBLE_EQ(r.rmse_m, std::sqrt(3.5));
  EXPECT_DOUBLE_EQ(r.mean_m, 1.5);
  EXPECT_DOUBLE_EQ(r.median_m, 1.5);
  EXPECT_DOUBLE_EQ(r.max_m, 3.0);
  EXPECT_EQ(r.lost, 1u);
  EXPECT_DOUBLE_EQ(r.lost_fraction, 0.25);
  EXPECT_DOUBLE_EQ(r.lost_threshold_m, 2.0);
  // An odd count takes the middle value; the threshold is a parameter.
  const AteResult three = computeAte(Points{{0, 0}, {1, 0}, {2, 0}}, Points{{0, 0}, {0, 0}, {0, 0}}, 0.5);
  EXPECT_DOUBLE_EQ(three.median_m, 1.0);
  EXPECT_EQ(three.lost, 2u);
}

TEST(LocalizationAte, AConstantOffsetIsRemovedOnlyByTheAlignment) {
  const Points truth{{0, 0}, {4, 1}, {9, -2}, {15, 0}};
  Points estimate;
  for (const auto& p : truth) estimate.push_back(p - Eigen::Vector2d(3, 4));
  const AteResult r = computeAte(estimate, truth);
  EXPECT_DOUBLE_EQ(r.rmse_m, 5.0);
  EXPECT_DOUBLE_EQ(r.median_m, 5.0);
  EXPECT_EQ(r.lost, 4u);
  EXPECT_NEAR(r.aligned_rmse_m, 0.0, 1e-12);
  EXPECT_NEAR(r.alignment_yaw_rad, 0.0, 1e-12);
  EXPECT_NEAR(r.alignment_translation_m.x(), 3.0, 1e-12);
  EXPECT_NEAR(r.alignment_translation_m.y(), 4.0, 1e-12);
}

TEST(LocalizationAte, AKnownRotationIsRecoveredByTheAlignment) {
  // truth = R(30 deg) * estimate + (2, -1): the alignment finds exactly that.
  const double angle = kPi / 6.0;
  const Eigen::Rotation2Dd R(angle);
  const Eigen::Vector2d t(2.0, -1.0);
  const Points estimate{{0, 0}, {10, 0}, {10, 5}, {0, 5}};
  Points truth;
  for (const auto& p : estimate) truth.push_back(R * p + t);
  const AteResult r = computeAte(estimate, truth);
  EXPECT_NEAR(r.aligned_rmse_m, 0.0, 1e-12);
  EXPECT_NEAR(r.alignment_yaw_rad, angle, 1e-12);
  EXPECT_NEAR(r.alignment_translation_m.x(), 2.0, 1e-12);
  EXPECT_NEAR(r.alignment_translation_m.y(), -1.0, 1e-12);
  // Unaligned, by hand: |R p + t - p| for each corner.
  double sum = 0.0;
  for (const auto& p : estimate) sum += (R * p + t - p).squaredNorm();
  EXPECT_NEAR(r.rmse_m, std::sqrt(sum / 4.0), 1e-12);
  // The other way round the alignment is the inverse.
  const Eigen::Isometry2d back = alignRigid2d(truth, estimate);
  EXPECT_NEAR(Eigen::Rotation2Dd(back.linear()).angle(), -angle, 1e-12);
}

TEST(LocalizationAte, TheAlignmentHasNoScale) {
  // A trajectory twice as long cannot be aligned by a rigid motion: the best
  // one is the identity, leaving 1 m at each end.
  const Points estimate{{-1, 0}, {1, 0}};
  const Points truth{{-2, 0}, {2, 0}};
  const AteResult r = computeAte(estimate, truth);
  EXPECT_NEAR(r.aligned_rmse_m, 1.0, 1e-12);
  EXPECT_NEAR(r.alignment_yaw_rad, 0.0, 1e-12);
  EXPECT_NEAR(r.alignment_translation_m.norm(), 0.0, 1e-12);
}

TEST(LocalizationAte, AlignmentMinimisesTheResidualUnderNoise) {
  // Perturbed positions: no small rotation or shift of the alignment lowers
  // the aligned residual.
  const Points estimate{{0, 0}, {5, 0.3}, {10, -0.2}, {14, 2}, {15, 7}};
  const Eigen::Rotation2Dd R(0.4);
  Points truth;
  const double noise[5][2] = {{0.1, -0.2}, {-0.3, 0.1}, {0.2, 0.2}, {0.0, -0.1}, {-0.1, 0.3}};
  for (size_t k = 0; k < estimate.size(); ++k)
    truth.push_back(R * estimate[k] + Eigen::Vector2d(1, 2) + Eigen::Vector2d(noise[k][0], noise[k][1]));
  const Eigen::Isometry2d T = alignRigid2d(estimate, truth);
  auto residual = [&](const Eigen::Isometry2d& A) {
    double s = 0;
    for (size_t k = 0; k < estimate.size(); ++k) s += (truth[k] - A * estimate[k]).squaredNorm();
    return s;
  };
  const double best = residual(T);
  for (double da : {-1e-3, 1e-3})
    EXPECT_GT(residual(Eigen::Isometry2d(Eigen::Rotation2Dd(da)) * T), best);
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(1e-3, 0), Eigen::Vector2d(0, -1e-3)}) {
    Eigen::Isometry2d shifted = T;
    shifted.translation() += d;
    EXPECT_GT(residual(shifted), best);
  }
  EXPECT_NEAR(Eigen::Rotation2Dd(T.linear()).angle(), 0.4, 0.05);
}

TEST(LocalizationAte, ThreeDimensionalPosesUseXAndYOnly) {
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = Eigen::Isometry3d::Identity();
  a.translation() = Eigen::Vector3d(1, 2, 3);
  b.translation() = Eigen::Vector3d(1, 3, -40);
  b.linear() = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const AteResult r = computeAte(std::vector<Eigen::Isometry3d>{a}, std::vector<Eigen::Isometry3d>{b});
  EXPECT_DOUBLE_EQ(r.rmse_m, 1.0);
}

TEST(LocalizationAte, EmptyAndMismatchedInputs) {
  const AteResult r = computeAte(Points{}, Points{});
  EXPECT_EQ(r.poses, 0u);
  EXPECT_EQ(r.rmse_m, 0.0);
  EXPECT_THROW(computeAte(Points{{0, 0}}, Points{}), std::invalid_argument);
  EXPECT_THROW(alignRigid2d(Points{{0, 0}}, Points{}), std::invalid_argument);
  // One pose: the alignment is a pure translation onto it.
  const AteResult one = computeAte(Points{{1, 1}}, Points{{4, 5}});
  EXPECT_DOUBLE_EQ(one.rmse_m, 5.0);
  EXPECT_NEAR(one.aligned_rmse_m, 0.0, 1e-12);
}

}  // namespace
}  // namespace cndt::localization
