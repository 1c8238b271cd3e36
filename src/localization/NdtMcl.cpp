#include "cndt_octomap/localization/NdtMcl.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::localization {

namespace {

constexpr double kPi = 3.14159265358979323846;

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("NdtMclSettings: " + what);
}

// A scan cell with the odometry's roll, pitch and z already applied (they
// are common to all particles), covariance packed as xx xy xz yy yz zz.
struct LevelledCell {
  double mx, my, mz;
  double a, b, d, e, f, g;
};

}  // namespace

void NdtMclSettings::validate() const {
  require(particles >= 1, "particles must be at least 1");
  require(initial_oversampling >= 1, "initial_oversampling must be at least 1");
  require(init_box_m >= 0.0 && std::isfinite(init_box_m), "init_box_m must be finite and >= 0");
  require(init_yaw_range_rad >= 0.0 && init_yaw_range_rad <= 2.0 * kPi, "init_yaw_range_rad must be in [0, 2 pi]");
  require(outlier_weight >= 0.0 && outlier_weight <= 1.0, "outlier_weight (c) must be in [0, 1]");
  require(d2 > 0.0 && std::isfinite(d2), "d2 must be positive");
  require(resample_threshold >= 0.0 && resample_threshold <= 1.0, "resample_threshold must be in [0, 1]");
  const MotionNoise& m = motion;
  for (double v : {m.xy_per_m, m.xy_per_rad, m.xy_floor_m, m.yaw_per_rad, m.yaw_per_m, m.yaw_floor_rad})
    require(v >= 0.0 && std::isfinite(v), "motion noise must be finite and >= 0");
  require(min_points_per_cell >= 3, "min_points_per_cell must be at least 3");
  require(min_range_m >= 0.0 && max_range_m > min_range_m, "need 0 <= min_range_m < max_range_m");
  require(threads >= 1, "threads must be at least 1");
}

double ndtMclScore(const MapGaussianGrid& map, const std::vector<ScanCell>& cells_sensor,
                   const Eigen::Isometry3d& T_world_sensor, double c, double d2, size_t* matched) {
  const Eigen::Matrix3d& R = T_world_sensor.linear();
  double score = 1.0;
  size_t hits = 0;
  for (const ScanCell& n : cells_sensor) {
    const Eigen::Vector3d mu = T_world_sensor * n.gaussian.mean;
    const Gaussian* m = map.find(mu);
    if (!m) continue;
    const Eigen::Matrix3d C = m->covariance + R * n.gaussian.covariance * R.transpose();
    const Eigen::Vector3d d = m->mean - mu;
    const double l = d.dot(C.ldlt().solve(d));
    if (!std::isfinite(l)) continue;
    score += c + (1.0 - c) * std::exp(-0.5 * d2 * l);
    ++hits;
  }
  if (matched) *matched = hits;
  return score;
}

struct NdtMcl::Workers {
  explicit Workers(unsigned threads) : arena(static_cast<int>(threads)) {}
  tbb::task_arena arena;
};

NdtMcl::NdtMcl(const ClusteredNdtOcTree& map, const NdtMclSettings& settings)
    : NdtMcl(std::make_shared<const MapGaussianGrid>(map), settings) {}

NdtMcl::NdtMcl(std::shared_ptr<const MapGaussianGrid> map, const NdtMclSettings& settings)
    : map_(std::move(map)), settings_(settings) {
  if (!map_) throw std::invalid_argument("NdtMcl: no map");
  settings_.validate();
  workers_ = std::make_unique<Workers>(settings_.threads);
}

NdtMcl::~NdtMcl() = default;

double NdtMcl::uniform01() {
  return static_cast<double>(rng_() >> 11) * 0x1.0p-53;  // [0, 1), 53 random bits
}

double NdtMcl::standardNormal() {
  // Box-Muller, written out: std::normal_distribution differs between
  // standard libraries, and results should not.
  const double u1 = 1.0 - uniform01();  // (0, 1]
  const double u2 = uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

void NdtMcl::initialize(const Eigen::Isometry3d& T_world_start, const Eigen::Isometry3d& T_odom_sensor) {
  rng_.seed(settings_.seed);
  const Pose2 centre = planarPart(T_world_start);
  const size_t count = settings_.particles * settings_.initial_oversampling;
  particles_.assign(count, Particle{});
  const double weight = 1.0 / static_cast<double>(count);
  for (Particle& p : particles_) {
    p.pose.x = centre.x + (uniform01() - 0.5) * settings_.init_box_m;
    p.pose.y = centre.y + (uniform01() - 0.5) * settings_.init_box_m;
    p.pose.yaw = wrapAngle(centre.yaw + (uniform01() - 0.5) * settings_.init_yaw_range_rad);
    p.weight = weight;
  }
  start(T_odom_sensor, T_world_start.translation().z());
}

void NdtMcl::initialize(const std::vector<Pose2>& particles, const Eigen::Isometry3d& T_odom_sensor, double z_m) {
  if (particles.empty()) throw std::invalid_argument("NdtMcl::initialize: no particles");
  rng_.seed(settings_.seed);
  particles_.clear();
  const double weight = 1.0 / static_cast<double>(particles.size());
  for (const Pose2& p : particles) particles_.push_back(Particle{{p.x, p.y, wrapAngle(p.yaw)}, weight});
  start(T_odom_sensor, z_m);
}

void NdtMcl::start(const Eigen::Isometry3d& T_odom_sensor, double z_m) {
  last_odometry_ = planarPart(T_odom_sensor);
  start_z_ = z_m;
  odometry_start_z_ = T_odom_sensor.translation().z();
  initialized_ = true;
  first_update_ = true;
  stats_ = NdtMclStepStats{};
  Attitude attitude = attitudeOf(T_odom_sensor);
  attitude.z = start_z_;
  computeEstimate(attitude);
}

void NdtMcl::predict(const Pose2& increment) {
  const MotionNoise& m = settings_.motion;
  const double travelled = std::hypot(increment.x, increment.y);
  const double turned = std::abs(increment.yaw);
  const double sd_xy = m.xy_per_m * travelled + m.xy_per_rad * turned + m.xy_floor_m;
  const double sd_yaw = m.yaw_per_rad * turned + m.yaw_per_m * travelled + m.yaw_floor_rad;
  for (Particle& p : particles_) {
    Pose2 noisy = increment;
    noisy.x += sd_xy * standardNormal();
    noisy.y += sd_xy * standardNormal();
    noisy.yaw += sd_yaw * standardNormal();
    p.pose = compose(p.pose, noisy);
  }
}

void NdtMcl::scoreParticles(const std::vector<ScanCell>& cells, const Attitude& attitude,
                            std::vector<double>& scores, std::vector<uint32_t>& matched) const {
  // Roll, pitch and z are the same for every particle: T = [Rz(yaw) R_rp | (x, y, z)],
  // so R_rp and z are applied once here and only yaw and x, y per particle.
  const Eigen::Matrix3d R_rp = (Eigen::AngleAxisd(attitude.pitch, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(attitude.roll, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
  std::vector<LevelledCell> levelled(cells.size());
  for (size_t n = 0; n < cells.size(); ++n) {
    const Eigen::Vector3d mu = R_rp * cells[n].gaussian.mean;
    const Eigen::Matrix3d S = R_rp * cells[n].gaussian.covariance * R_rp.transpose();
    levelled[n] = {mu.x(), mu.y(), mu.z() + attitude.z, S(0, 0), S(0, 1), S(0, 2), S(1, 1), S(1, 2), S(2, 2)};
  }

  const MapGaussianGrid& grid = *map_;
  const double c = settings_.outlier_weight;
  const double half_d2 = 0.5 * settings_.d2;
  const size_t count = particles_.size();
  scores.assign(count, 1.0);
  matched.assign(count, 0);

  auto scoreRange = [&](const tbb::blocked_range<size_t>& range) {
    for (size_t i = range.begin(); i != range.end(); ++i) {
      const Pose2& p = particles_[i].pose;
      const double cs = std::cos(p.yaw), sn = std::sin(p.yaw);
      const double cc = cs * cs, ss = sn * sn, csn = cs * sn;
      double score = 1.0;
      uint32_t hits = 0;
      for (const LevelledCell& n : levelled) {
        // T mu_n
        const Eigen::Vector3d m(cs * n.mx - sn * n.my + p.x, sn * n.mx + cs * n.my + p.y, n.mz);
        const MapGaussianGrid::CompactGaussian* cell = grid.findCompact(m);
        if (!cell) continue;
        // Sigma_m + R Sigma_n R^T, with R = Rz(yaw) on the levelled covariance.
        const float* M = cell->covariance;
        const double A = M[0] + cc * n.a - 2.0 * csn * n.b + ss * n.e;
        const double B = M[1] + csn * (n.a - n.e) + (cc - ss) * n.b;
        const double D = M[2] + cs * n.d - sn * n.f;
        const double E = M[3] + ss * n.a + 2.0 * csn * n.b + cc * n.e;
        const double F = M[4] + sn * n.d + cs * n.f;
        const double G = M[5] + n.g;
        // l = d^T C^-1 d through the adjugate of the symmetric C.
        const double c00 = E * G - F * F, c11 = A * G - D * D, c22 = A * E - B * B;
        const double c01 = D * F - B * G, c02 = B * F - D * E, c12 = B * D - A * F;
        const double det = A * c00 + B * c01 + D * c02;
        if (!(det > 0.0)) continue;
        const double dx = cell->mean[0] - m.x(), dy = cell->mean[1] - m.y(), dz = cell->mean[2] - m.z();
        const double q = dx * dx * c00 + dy * dy * c11 + dz * dz * c22 +
                         2.0 * (dx * dy * c01 + dx * dz * c02 + dy * dz * c12);
        const double l = q / det;
        if (!std::isfinite(l)) continue;
        score += c + (1.0 - c) * std::exp(-half_d2 * l);
        ++hits;
      }
      scores[i] = score;
      matched[i] = hits;
    }
  };
  workers_->arena.execute([&] { tbb::parallel_for(tbb::blocked_range<size_t>(0, count, 8), scoreRange); });
}

void NdtMcl::computeEstimate(const Attitude& attitude) {
  double x = 0.0, y = 0.0, c = 0.0, s = 0.0, total = 0.0;
  for (const Particle& p : particles_) {
    x += p.weight * p.pose.x;
    y += p.weight * p.pose.y;
    c += p.weight * std::cos(p.pose.yaw);
    s += p.weight * std::sin(p.pose.yaw);
    total += p.weight;
  }
  Pose2 mean;
  if (total > 0.0) mean = {x / total, y / total, std::atan2(s, c)};
  estimate_ = toIsometry(mean, attitude);
}

void NdtMcl::resample() {
  // Systematic (low-variance) resampling: one uniform offset, N equally
  // spaced pointers into the cumulative weights.
  const size_t n = settings_.particles;
  std::vector<Particle> next;
  next.reserve(n);
  const double step = 1.0 / static_cast<double>(n);
  double pointer = uniform01() * step;
  double cumulative = particles_.front().weight;
  size_t i = 0;
  for (size_t j = 0; j < n; ++j) {
    while (cumulative < pointer && i + 1 < particles_.size()) cumulative += particles_[++i].weight;
    next.push_back(Particle{particles_[i].pose, step});
    pointer += step;
  }
  particles_ = std::move(next);
}

Eigen::Isometry3d NdtMcl::update(const Eigen::Isometry3d& T_odom_sensor,
                                 const std::vector<Eigen::Vector3d>& points_sensor) {
  if (!initialized_) throw std::logic_error("NdtMcl::update before initialize");
  const auto start = Clock::now();
  stats_ = NdtMclStepStats{};

  // 1. predict with the odometry increment (none on the first update: the
  //    particles were drawn at this instant)
  const Pose2 odometry = planarPart(T_odom_sensor);
  if (!first_update_) predict(between(last_odometry_, odometry));
  last_odometry_ = odometry;
  Attitude attitude = attitudeOf(T_odom_sensor);
  attitude.z = start_z_ + (T_odom_sensor.translation().z() - odometry_start_z_);

  // 2. the scan's NDT cells at the map's resolution
  const auto cells_start = Clock::now();
  ScanCellSettings cell_settings;
  cell_settings.resolution_m = map_->resolution();
  cell_settings.min_points = settings_.min_points_per_cell;
  cell_settings.eigenvalue_ratio = map_->eigenvalueRatio();
  cell_settings.min_range_m = settings_.min_range_m;
  cell_settings.max_range_m = settings_.max_range_m;
  const std::vector<ScanCell> cells = computeScanCells(points_sensor, cell_settings);
  stats_.scan_points = points_sensor.size();
  stats_.scan_cells = cells.size();
  stats_.seconds_scan_cells = secondsSince(cells_start);

  // 3. distribution-to-distribution scores
  const auto scoring_start = Clock::now();
  std::vector<double> scores;
  std::vector<uint32_t> matched;
  scoreParticles(cells, attitude, scores, matched);
  stats_.particles_scored = particles_.size();
  stats_.seconds_scoring = secondsSince(scoring_start);

  // 4. weights multiplied by the scores and normalised (in particle order)
  double total = 0.0;
  for (size_t i = 0; i < particles_.size(); ++i) total += (particles_[i].weight *= scores[i]);
  if (total > 0.0 && std::isfinite(total)) {
    for (Particle& p : particles_) p.weight /= total;
  } else {
    for (Particle& p : particles_) p.weight = 1.0 / static_cast<double>(particles_.size());
  }
  double sum_sq = 0.0;
  size_t best = 0;
  for (size_t i = 0; i < particles_.size(); ++i) {
    sum_sq += particles_[i].weight * particles_[i].weight;
    if (particles_[i].weight > particles_[best].weight) best = i;
  }
  stats_.effective_sample_size = 1.0 / sum_sq;
  stats_.matched_cells = matched[best];

  // 5. the weighted mean, before resampling discards information
  computeEstimate(attitude);

  // 6. resample when the weights have degenerated, and always after the
  //    oversampled initial set
  if (particles_.size() != settings_.particles ||
      stats_.effective_sample_size < settings_.resample_threshold * static_cast<double>(settings_.particles)) {
    resample();
    stats_.resampled = true;
  }
  first_update_ = false;
  stats_.seconds_total = secondsSince(start);
  return estimate_;
}

}  // namespace cndt::localization
