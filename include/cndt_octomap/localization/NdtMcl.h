#pragma once
// NDT-MCL: Monte-Carlo localization of a LiDAR in a map of NDT cells
// (Saarinen, Andreasson, Stoyanov, Lilienthal: "Normal Distributions
// Transform Monte-Carlo Localization (NDT-MCL)", IROS 2013), as the
// reference implementation does it:
//
//   1. predict: every particle moves by the odometry increment plus noise
//      proportional to it (MotionNoise);
//   2. the scan becomes NDT cells at the map's resolution (ScanCells.h);
//   3. each particle is scored by distribution-to-distribution matching of
//      every transformed scan cell n against the map cell that contains its
//      mean:  w = 1 + sum_n [c + (1 - c) exp(-d2 l_n / 2)],
//      l_n = (mu_m - T mu_n)^T (Sigma_m + R Sigma_n R^T)^-1 (mu_m - T mu_n);
//   4. weights are multiplied by the scores and normalised;
//   5. systematic resampling when the effective sample size 1 / sum w^2
//      falls below a fraction of the particle count;
//   6. the estimate is the weighted mean (yaw from the weighted mean of
//      (cos, sin): the projection of the weighted sum of rotations).
//
// The state is planar (x, y, yaw). z, roll and pitch come from the odometry:
// roll and pitch as it reports them (gravity-referenced, unchanged by a yaw
// offset between the odometry and the map frame), z as the start pose's z
// plus the odometry's change of height since initialisation.
//
// Threads: particles are scored in parallel (NdtMclSettings::threads, in a
// task arena of the filter's own; no process-wide setting). Random numbers
// are drawn in particle order from one seeded generator outside the parallel
// part, and each particle's score is summed by one thread in scan-cell
// order, so for a given seed the output is the same bit for bit whatever the
// thread count.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "cndt_octomap/localization/MapGaussianGrid.h"
#include "cndt_octomap/localization/Pose2.h"
#include "cndt_octomap/localization/ScanCells.h"

namespace cndt {
class ClusteredNdtOcTree;
}

namespace cndt::localization {

/// Noise the prediction adds to each particle's odometry increment (one
/// standard deviation, drawn independently for x, y in the particle's frame
/// and for yaw), proportional to the increment plus a floor.
struct MotionNoise {
  double xy_per_m = 0.1;        ///< m of x and y noise per m travelled
  double xy_per_rad = 0.05;     ///< m of x and y noise per rad turned
  double xy_floor_m = 0.02;     ///< m, added every step
  double yaw_per_rad = 0.1;     ///< rad of yaw noise per rad turned
  double yaw_per_m = 0.005;     ///< rad of yaw noise per m travelled
  double yaw_floor_rad = 0.002; ///< rad, added every step
};

struct NdtMclSettings {
  size_t particles = 1000;         ///< N, kept after the first update
  /// The initialisation draws this many times N particles; the first update
  /// resamples them to N.
  size_t initial_oversampling = 10;
  /// Edge of the square (m) around the start position over which the
  /// initial particles are uniform: 20 is the reference's "[-20, 20] m".
  double init_box_m = 20.0;
  /// Width of the interval of initial headings around the start yaw (rad);
  /// 2 pi: all headings.
  double init_yaw_range_rad = 6.283185307179586;
  /// c: score of a matched scan cell however far from its map cell.
  double outlier_weight = 0.1;
  /// d2: scale of the Mahalanobis distance in the score.
  double d2 = 0.05;
  /// Resample when the effective sample size falls below this fraction of N.
  double resample_threshold = 0.5;
  MotionNoise motion;
  /// Scan cells: points a voxel needs for a Gaussian.
  uint32_t min_points_per_cell = 3;
  /// Scan points outside [min_range_m, max_range_m] from the sensor are
  /// dropped (m).
  double min_range_m = 2.5;
  double max_range_m = 120.0;
  /// Threads scoring particles (>= 1); the output does not depend on it.
  unsigned threads = 1;
  /// Seed of the filter's random numbers (initialisation, motion noise,
  /// resampling).
  uint64_t seed = 1;

  /// Throws std::invalid_argument naming the first setting out of range.
  void validate() const;
};

struct Particle {
  Pose2 pose;
  double weight = 0.0;  ///< normalised: the weights of all particles sum to 1
};

/// What the last update() did.
struct NdtMclStepStats {
  size_t scan_points = 0;               ///< points given
  size_t scan_cells = 0;                ///< NDT cells made of them
  size_t particles_scored = 0;          ///< N, or the oversampled set on the first update
  size_t matched_cells = 0;             ///< scan cells that found a map Gaussian, for the heaviest particle
  double effective_sample_size = 0.0;   ///< 1 / sum w^2 after weighting
  bool resampled = false;
  double seconds_scan_cells = 0.0;
  double seconds_scoring = 0.0;
  double seconds_total = 0.0;
};

/// The score of one pose, computed directly from the formula (the filter's
/// hot loop computes the same in its own arrangement, from a single-
/// precision copy of the map's Gaussians): 1 + sum over the scan cells n
/// whose transformed mean falls in a map cell m with a Gaussian of
/// c + (1 - c) exp(-d2 l_n / 2). `matched`, if given, receives the number
/// of those cells.
double ndtMclScore(const MapGaussianGrid& map, const std::vector<ScanCell>& cells_sensor,
                   const Eigen::Isometry3d& T_world_sensor, double c, double d2, size_t* matched = nullptr);

class NdtMcl {
 public:
  /// Caches the map's Gaussians (MapGaussianGrid); the map is only read and
  /// is not needed afterwards. Throws std::invalid_argument for bad settings.
  NdtMcl(const ClusteredNdtOcTree& map, const NdtMclSettings& settings = {});
  /// Shares a grid already built (several filters on one map).
  NdtMcl(std::shared_ptr<const MapGaussianGrid> map, const NdtMclSettings& settings = {});
  ~NdtMcl();
  NdtMcl(const NdtMcl&) = delete;
  NdtMcl& operator=(const NdtMcl&) = delete;

  /// Draws initial_oversampling * N particles uniformly over the box of
  /// init_box_m around the position of `T_world_start` and the yaw interval
  /// of init_yaw_range_rad around its yaw; reseeds the generator.
  /// `T_odom_sensor` is the odometry's pose at the same instant: later
  /// increments are taken from it, and z from its change.
  void initialize(const Eigen::Isometry3d& T_world_start, const Eigen::Isometry3d& T_odom_sensor);

  /// Starts from the given particles (equal weights) instead of the uniform
  /// box: for a multi-hypothesis start or a filter resumed elsewhere. `z_m`
  /// is the sensor's height in the map frame at this instant. If their
  /// number differs from N, the first update resamples them to N.
  /// Reseeds the generator. Throws std::invalid_argument for no particles.
  void initialize(const std::vector<Pose2>& particles, const Eigen::Isometry3d& T_odom_sensor, double z_m);

  /// One filter step with the odometry pose of the scan and the scan's
  /// points in the sensor frame. Returns the new estimate of T_world_sensor.
  /// Throws std::logic_error before initialize().
  Eigen::Isometry3d update(const Eigen::Isometry3d& T_odom_sensor,
                           const std::vector<Eigen::Vector3d>& points_sensor);

  bool initialized() const { return initialized_; }
  /// The weighted mean of the particles (T_world_sensor).
  const Eigen::Isometry3d& estimate() const { return estimate_; }
  const std::vector<Particle>& particles() const { return particles_; }
  const NdtMclStepStats& lastStepStats() const { return stats_; }
  const NdtMclSettings& settings() const { return settings_; }
  const MapGaussianGrid& mapGaussians() const { return *map_; }

 private:
  struct Workers;  // the task arena (TBB stays out of this header)

  void start(const Eigen::Isometry3d& T_odom_sensor, double z_m);
  void predict(const Pose2& increment);
  void scoreParticles(const std::vector<ScanCell>& cells, const Attitude& attitude, std::vector<double>& scores,
                      std::vector<uint32_t>& matched) const;
  void computeEstimate(const Attitude& attitude);
  void resample();
  double uniform01();
  double standardNormal();

  std::shared_ptr<const MapGaussianGrid> map_;
  NdtMclSettings settings_;
  std::unique_ptr<Workers> workers_;
  std::mt19937_64 rng_;
  std::vector<Particle> particles_;
  bool initialized_ = false;
  bool first_update_ = true;
  Pose2 last_odometry_;
  double start_z_ = 0.0;
  double odometry_start_z_ = 0.0;
  Eigen::Isometry3d estimate_ = Eigen::Isometry3d::Identity();
  NdtMclStepStats stats_;
};

}  // namespace cndt::localization
