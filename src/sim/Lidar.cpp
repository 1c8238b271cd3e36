#include "cndt_octomap/sim/Lidar.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "Random.h"

namespace cndt::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

void validate(const LidarSettings& s) {
  if (s.beams < 1 || s.azimuth_steps < 1) throw std::invalid_argument("LiDAR needs at least one beam and one column");
  if (!(s.rate_hz > 0.0)) throw std::invalid_argument("LiDAR rate must be positive");
  if (!(s.max_range_m > s.min_range_m) || s.min_range_m < 0.0)
    throw std::invalid_argument("LiDAR needs 0 <= min_range_m < max_range_m");
  if (s.range_noise_sd_m < 0.0 || s.intensity_noise_sd < 0.0 || s.dropout_probability < 0.0 ||
      s.dropout_probability > 1.0)
    throw std::invalid_argument("LiDAR noise settings out of range");
}

}  // namespace

float returnIntensity(float reflectivity, double cos_incidence, double range_m) {
  // Lambert-like falloff with a floor (real returns at grazing angles are
  // weak but not zero), and a slow, linear loss with range (a third at 120 m).
  const double v = reflectivity * (0.35 + 0.65 * std::clamp(cos_incidence, 0.0, 1.0)) *
                   (1.0 - std::clamp(range_m, 0.0, 360.0) / 360.0);
  return static_cast<float>(std::clamp(v, 0.0, 1.0));
}

LidarSweep::LidarSweep(const LidarSettings& settings) : settings_(settings) {
  validate(settings_);
  const auto beams = static_cast<size_t>(settings_.beams);
  const auto cols = static_cast<size_t>(settings_.azimuth_steps);
  for (size_t b = 0; b < beams; ++b) {
    const double f = beams == 1 ? 0.0 : static_cast<double>(b) / static_cast<double>(beams - 1);
    const double el =
        (settings_.max_elevation_deg + f * (settings_.min_elevation_deg - settings_.max_elevation_deg)) * kPi / 180.0;
    sin_el_.push_back(std::sin(el));
    cos_el_.push_back(std::cos(el));
  }
  for (size_t c = 0; c < cols; ++c) {
    // From behind (azimuth pi), turning clockwise seen from above.
    const double az = kPi - 2.0 * kPi * (static_cast<double>(c) + 0.5) / static_cast<double>(cols);
    sin_az_.push_back(std::sin(az));
    cos_az_.push_back(std::cos(az));
  }
}

double LidarSweep::columnTimeOffset(size_t column) const {
  const double f = (static_cast<double>(column) + 0.5) / static_cast<double>(columns());
  return (f - 0.5) / settings_.rate_hz;
}

void LidarSweep::begin(SimulatedScan& out, uint64_t noise_seed) {
  out_ = &out;
  noise_seed_ = noise_seed;
  // One slot per ray, beam-major; fireColumn writes every slot of its column.
  out.points.resize(beams() * columns());
  out.labels.resize(beams() * columns());
}

void LidarSweep::fireColumn(size_t column, const SceneSnapshot& scene, const Eigen::Isometry3d& T_world_sensor) {
  const Eigen::Vector3d origin = T_world_sensor.translation();
  const Eigen::Matrix3d R = T_world_sensor.linear();
  const size_t cols = columns();
  for (size_t beam = 0; beam < beams(); ++beam) {
    const size_t slot = beam * cols + column;
    // Intensity -1 marks a ray without a return until finish() drops it.
    out_->points[slot] = Eigen::Vector4f(0.0f, 0.0f, 0.0f, -1.0f);
    out_->labels[slot] = 0;
    const Eigen::Vector3d dir_sensor = beamDirection(beam, column);
    const Eigen::Vector3d dir = R * dir_sensor;
    const RayHit hit = scene.castRay(origin, dir, settings_.max_range_m);
    if (!hit.hit) continue;
    // Counter-based draws: the key names the ray, not a position in a stream.
    // One Box-Muller pair gives the range and the intensity noise.
    const uint64_t key = mixSeed(noise_seed_, slot);
    if (unitFromBits(mix64(key)) < settings_.dropout_probability) continue;
    const double radius = std::sqrt(-2.0 * std::log(1.0 - unitFromBits(mix64(key + 1))));
    const double angle = 6.283185307179586 * unitFromBits(mix64(key + 2));
    const double range = hit.distance_m + settings_.range_noise_sd_m * radius * std::cos(angle);
    if (range < settings_.min_range_m || range > settings_.max_range_m) continue;
    const double cos_incidence = std::abs(dir.dot(hit.normal));
    const double intensity = returnIntensity(hit.reflectivity, cos_incidence, range) +
                             settings_.intensity_noise_sd * radius * std::sin(angle);
    const Eigen::Vector3d p = range * dir_sensor;
    out_->points[slot] = Eigen::Vector4f(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                         static_cast<float>(p.z()),
                                         static_cast<float>(std::clamp(intensity, 0.0, 1.0)));
    out_->labels[slot] = hit.label;
  }
}

void LidarSweep::finish() {
  auto& points = out_->points;
  auto& labels = out_->labels;
  size_t kept = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (points[i].w() < 0.0f) continue;
    points[kept] = points[i];
    labels[kept] = labels[i];
    ++kept;
  }
  points.resize(kept);
  labels.resize(kept);
  out_ = nullptr;
}

void scanScene(const SceneSnapshot& scene, const Eigen::Isometry3d& T_world_sensor, const LidarSettings& settings,
               uint64_t noise_seed, SimulatedScan& out) {
  LidarSweep sweep(settings);
  sweep.begin(out, noise_seed);
  for (size_t c = 0; c < sweep.columns(); ++c) sweep.fireColumn(c, scene, T_world_sensor);
  sweep.finish();
  out.T_world_sensor = T_world_sensor;
}

SimulatedScan scanScene(const SceneSnapshot& scene, const Eigen::Isometry3d& T_world_sensor,
                        const LidarSettings& settings, uint64_t noise_seed) {
  SimulatedScan scan;
  scanScene(scene, T_world_sensor, settings, noise_seed, scan);
  return scan;
}

}  // namespace cndt::sim
