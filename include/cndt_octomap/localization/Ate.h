#pragma once
// Absolute trajectory error (ATE) of an estimated trajectory against ground
// truth, pose k against pose k, on the 2D translation (x, y):
//   - unaligned, as Saarinen et al. 2013 reported NDT-MCL (the estimate is
//     in the map frame, so no alignment is needed and none hides an offset);
//   - aligned as Sturm et al. define ATE (TUM RGB-D benchmark): first the
//     rigid motion (rotation + translation, no scale) that best maps the
//     estimate onto the truth in the least-squares sense, in closed form
//     (Horn 1987 / Umeyama 1991; in the plane the rotation angle is
//     atan2(sum of cross products, sum of dot products) of the centred
//     positions).

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

namespace cndt::localization {

struct AteResult {
  size_t poses = 0;
  double rmse_m = 0.0;          ///< sqrt(mean |e_k|^2), unaligned
  double aligned_rmse_m = 0.0;  ///< the same after the rigid alignment
  // Of the unaligned errors |e_k|:
  double mean_m = 0.0;
  double median_m = 0.0;  ///< mean of the two middle values for an even count
  double max_m = 0.0;
  size_t lost = 0;             ///< poses with |e_k| > lost_threshold_m
  double lost_fraction = 0.0;  ///< lost / poses
  double lost_threshold_m = 2.0;
  /// The alignment: truth ~ R(yaw) * estimate + translation.
  double alignment_yaw_rad = 0.0;
  Eigen::Vector2d alignment_translation_m = Eigen::Vector2d::Zero();
};

/// The rigid motion T (rotation about z, translation in x, y) minimising
/// sum |truth_k - T estimate_k|^2. Identity for fewer than one pose; a pure
/// translation when all positions coincide. Throws std::invalid_argument if
/// the sizes differ.
Eigen::Isometry2d alignRigid2d(const std::vector<Eigen::Vector2d>& estimate,
                               const std::vector<Eigen::Vector2d>& truth);

/// |truth_k - estimate_k| for every k. Throws std::invalid_argument if the
/// sizes differ.
std::vector<double> translationErrors2d(const std::vector<Eigen::Vector2d>& estimate,
                                        const std::vector<Eigen::Vector2d>& truth);

/// Throws std::invalid_argument if the sizes differ; all zeros for no poses.
AteResult computeAte(const std::vector<Eigen::Vector2d>& estimate, const std::vector<Eigen::Vector2d>& truth,
                     double lost_threshold_m = 2.0);
/// The same on the x, y of 3D poses.
AteResult computeAte(const std::vector<Eigen::Isometry3d>& estimate, const std::vector<Eigen::Isometry3d>& truth,
                     double lost_threshold_m = 2.0);

}  // namespace cndt::localization
