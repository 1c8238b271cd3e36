#pragma once
// A spinning multi-beam LiDAR modelled on the Velodyne HDL-64E of KITTI.
//
// Sensor frame as KITTI stores points: x forward, y left, z up. One sweep
// fires `azimuth_steps` columns of `beams` lasers, starting behind the
// sensor and turning clockwise seen from above (as the HDL-64E does), so the
// sensor faces forward half-way through the sweep: the scan's time stamp and
// pose refer to that instant. Points are written ring by ring, top beam
// first, each ring in firing order.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "cndt_octomap/sim/RayCaster.h"

namespace cndt::sim {

struct LidarSettings {
  int beams = 64;                    ///< lasers, elevations evenly spaced
  double max_elevation_deg = 2.0;    ///< top beam
  double min_elevation_deg = -24.8;  ///< bottom beam
  int azimuth_steps = 2000;          ///< columns per sweep
  double rate_hz = 10.0;             ///< sweeps per second
  double max_range_m = 120.0;
  double min_range_m = 1.0;          ///< closer returns are discarded
  double range_noise_sd_m = 0.02;    ///< Gaussian, along the beam
  double dropout_probability = 0.02; ///< returns lost at random
  double intensity_noise_sd = 0.02;  ///< Gaussian, on the [0,1] intensity
  double mount_height_m = 1.73;      ///< above the ego vehicle's ground point
  /// Sensor (and moving objects) advance during the sweep: each column is
  /// fired from the pose at its own time and its points stay in that
  /// column's sensor frame, uncorrected, as a real sensor delivers them.
  /// The scan's pose and the ground-truth boxes still refer to its time stamp.
  bool rolling_shutter = false;
  /// With rolling_shutter: moving objects are re-placed this many times per
  /// sweep (the sensor pose is exact per column).
  int rolling_shutter_slices = 20;
};

/// One sweep as written to a SemanticKITTI sequence.
struct SimulatedScan {
  std::vector<Eigen::Vector4f> points;  ///< sensor frame x, y, z (m), intensity in [0,1]
  std::vector<uint32_t> labels;         ///< SemanticKITTI encoding, one per point
  Eigen::Isometry3d T_world_sensor = Eigen::Isometry3d::Identity();  ///< at time_s
  double time_s = 0.0;                  ///< within the traversal
};

/// Fires the columns of one sweep one at a time, each from its own sensor
/// pose and scene (so a caller can move both within the sweep), writing the
/// returns straight into a SimulatedScan whose buffers are reused from scan
/// to scan. Noise is drawn per ray from (noise_seed, column, beam), not from
/// a running generator, so a ray's noise does not depend on what other rays
/// hit.
class LidarSweep {
 public:
  explicit LidarSweep(const LidarSettings& settings);

  size_t columns() const { return cos_az_.size(); }
  size_t beams() const { return cos_el_.size(); }
  /// Fire time of `column` relative to the scan's time stamp (s).
  double columnTimeOffset(size_t column) const;
  /// Direction of (beam, column) in the sensor frame (unit).
  Eigen::Vector3d beamDirection(size_t beam, size_t column) const {
    return {cos_el_[beam] * cos_az_[column], cos_el_[beam] * sin_az_[column], sin_el_[beam]};
  }

  /// Starts a sweep into `out` (its previous content is discarded).
  void begin(SimulatedScan& out, uint64_t noise_seed);
  void fireColumn(size_t column, const SceneSnapshot& scene, const Eigen::Isometry3d& T_world_sensor);
  /// Drops the rays without a return, leaving the points in ring order (top
  /// beam first), in the sensor frame.
  void finish();

 private:
  LidarSettings settings_;
  uint64_t noise_seed_ = 0;
  SimulatedScan* out_ = nullptr;
  std::vector<double> sin_el_, cos_el_, sin_az_, cos_az_;
};

/// A whole sweep of a static scene from one pose (no motion in the sweep).
SimulatedScan scanScene(const SceneSnapshot& scene, const Eigen::Isometry3d& T_world_sensor,
                        const LidarSettings& settings, uint64_t noise_seed);
/// The same into `out`, reusing its buffers.
void scanScene(const SceneSnapshot& scene, const Eigen::Isometry3d& T_world_sensor, const LidarSettings& settings,
               uint64_t noise_seed, SimulatedScan& out);

/// Intensity model: reflectivity scaled by the incidence angle, fading slowly
/// with range, before noise. Plausible for KITTI-like values in [0,1].
float returnIntensity(float reflectivity, double cos_incidence, double range_m);

}  // namespace cndt::sim
