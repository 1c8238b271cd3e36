#pragma once
// Registration of a scan against the map being built: point-to-distribution
// NDT (P2D-NDT) against the Gaussians of the map's occupied cells.
//
// The scan is reduced to voxel centroids c_i. Each centroid, moved by the
// candidate correction C, is compared with the Gaussians N(mu_j, Sigma_j) of
// the up to eight occupied cells around it (the 2x2x2 block of cells nearest
// to it). The score to maximise is the NDT score
//   s(C) = sum_i sum_j exp(-m_ij / 2),  m_ij = (C c_i - mu_j)^T S_j^-1 (C c_i - mu_j),
// with S_j = Sigma_j + sigma_l^2 I: the map's regularised covariance widened
// by an inflation sigma_l that shrinks level by level (coarse to fine), so
// the first level pulls from far and the last is as sharp as the cells.
// Each level runs Gauss-Newton on the weighted residuals with the weights
// w_ij = exp(-m_ij / 2) of the current estimate (iteratively reweighted
// least squares, which is what maximising s amounts to). The increment is
// a rotation about the sensor (well conditioned for a scan seen from there)
// followed by a translation.
//
// Deterministic for any thread count: the normal equations are summed in
// blocks of a fixed number of centroids, each block in order, and the blocks
// in order. The map is only read.

#include <cstddef>
#include <cstdint>

#include <Eigen/Geometry>
#include <octomap/Pointcloud.h>

namespace cndt {
class ClusteredNdtOcTree;
}

namespace cndt::registration {

struct ScanMatchSettings {
  /// Edge of the voxels the scan is reduced to (m); 0: max(0.5 resolution,
  /// 0.3 m), coarse enough that a centroid averages several points and fine
  /// enough to keep the edges of walls.
  double voxel_m = 0.0;
  /// Points nearer or farther from the sensor than this are not matched (m).
  double min_range_m = 2.5;
  double max_range_m = 80.0;
  /// Inflation sigma_l of the map's covariances at the first and the last
  /// level (m), and the number of levels between them (geometric steps).
  /// 0 at the first level: half the map's resolution.
  double coarse_inflation_m = 0.0;
  double fine_inflation_m = 0.03;
  unsigned levels = 3;
  /// Gauss-Newton iterations per level, at most; a level ends early once an
  /// increment is below both tolerances.
  unsigned iterations_per_level = 10;
  double tolerance_m = 1e-4;
  double tolerance_rad = 1e-5;
  /// Acceptance: a correction that moves the scan from its initial guess
  /// by more than this is not trusted (a poorly constrained match, e.g. a
  /// featureless road), and the initial guess is kept.
  double max_step_m = 0.5;
  double max_step_rad = 0.035;  // 2 degrees
  /// Centroids that must find a Gaussian for a match to be tried at all.
  size_t min_matched_centroids = 100;
  /// Threads for the sums (>= 1); the result does not depend on it.
  unsigned threads = 1;

  /// Throws std::invalid_argument naming the first setting out of range.
  void validate() const;
  /// The defaults with the map's range limits (capped at 80 m: farther
  /// points are sparse and noisy) and its thread count.
  static ScanMatchSettings forMap(const ClusteredNdtOcTree& map);
};

struct ScanMatchResult {
  /// The correction found (world frame, applied to the given points):
  /// equal to the initial guess unless `accepted`.
  Eigen::Isometry3d correction = Eigen::Isometry3d::Identity();
  /// False when the scan was too sparse against the map, or the step was
  /// beyond the acceptance bounds (see ScanMatchSettings).
  bool accepted = false;
  size_t centroids = 0;          ///< voxel centroids of the scan used
  size_t matched_centroids = 0;  ///< of them, with a Gaussian around at the end
  unsigned iterations = 0;       ///< Gauss-Newton iterations over all levels
  double step_m = 0.0;           ///< translation from the initial guess (m)
  double step_rad = 0.0;         ///< rotation from the initial guess (rad)
  double score = 0.0;            ///< s(C) / centroids at the last level
};

/// Registers a scan given in the world frame (points and sensor origin, as
/// insertPointCloud takes them) against `map`, starting from the correction
/// `initial` (applied to the points before matching). An empty map or a
/// scan with too few matched centroids leaves the initial guess.
ScanMatchResult matchScan(const ClusteredNdtOcTree& map, const octomap::Pointcloud& world_points,
                          const Eigen::Vector3d& world_origin, const Eigen::Isometry3d& initial,
                          const ScanMatchSettings& settings = {});

}  // namespace cndt::registration
