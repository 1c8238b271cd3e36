#include "cndt_octomap/sim/PoseError.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "Random.h"

namespace cndt::sim {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
/// Keeps the pose error's draws apart from every other use of the seed.
constexpr uint64_t kPoseErrorStream = 0x9053E7707ull;

Eigen::Matrix3d rotationFromAngles(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

template <size_t N>
std::array<double, N> normals(Rng& rng) {
  std::array<double, N> n{};
  for (double& v : n) v = rng.normal();
  return n;
}

void requireFinite(double v, const char* name) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string("pose error: ") + name + " must be finite");
}
void requireNonNegative(double v, const char* name) {
  requireFinite(v, name);
  if (v < 0.0) throw std::invalid_argument(std::string("pose error: ") + name + " must be >= 0");
}
void requirePositive(double v, const char* name) {
  requireFinite(v, name);
  if (v <= 0.0) throw std::invalid_argument(std::string("pose error: ") + name + " must be > 0");
}

void validate(const PoseErrorSettings& s) {
  requireNonNegative(s.scale, "scale");
  const OdometryErrorSettings& o = s.odometry;
  requireNonNegative(o.along_sd_m, "odometry along_sd_m");
  requireNonNegative(o.across_sd_m, "odometry across_sd_m");
  requireFinite(o.scale_error, "odometry scale_error");
  if (o.scale_error <= -1.0) throw std::invalid_argument("pose error: odometry scale_error must be > -1");
  requireNonNegative(o.yaw_random_walk_deg, "odometry yaw_random_walk_deg");
  requireFinite(o.yaw_bias_deg, "odometry yaw_bias_deg");
  requireNonNegative(o.tilt_random_walk_deg, "odometry tilt_random_walk_deg");
  const SlamErrorSettings& m = s.slam;
  requireNonNegative(m.heading_sd_deg, "slam heading_sd_deg");
  requireNonNegative(m.tilt_sd_deg, "slam tilt_sd_deg");
  requirePositive(m.correlation_length_m, "slam correlation_length_m");
  requireNonNegative(m.scale_sd, "slam scale_sd");
  requireNonNegative(m.drift_sd_m, "slam drift_sd_m");
  requirePositive(m.bound_length_m, "slam bound_length_m");
  requireNonNegative(m.jitter_sd_m, "slam jitter_sd_m");
  requireNonNegative(m.jitter_deg, "slam jitter_deg");
}

// Each relative motion D = T_{k-1}^-1 T_k as the odometry measures it, in
// the frame of scan k-1, composed onto the previous reported pose.
std::vector<Eigen::Isometry3d> odometryPoses(const std::vector<Eigen::Isometry3d>& truth,
                                             const OdometryErrorSettings& o, double scale, Rng& rng) {
  std::vector<Eigen::Isometry3d> out(truth.size());
  out[0] = truth[0];
  for (size_t k = 1; k < truth.size(); ++k) {
    const auto n = normals<6>(rng);
    const Eigen::Isometry3d D = truth[k - 1].inverse() * truth[k];
    const Eigen::Vector3d t = D.translation();
    const double distance = t.norm();
    // Noise along the motion and across it; standing still, "along" is the
    // sensor's forward axis.
    const Eigen::Vector3d along = distance > 1e-9 ? Eigen::Vector3d(t / distance) : Eigen::Vector3d::UnitX();
    Eigen::Vector3d lateral = Eigen::Vector3d::UnitZ().cross(along);
    lateral = lateral.norm() > 1e-6 ? Eigen::Vector3d(lateral.normalized()) : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d vertical = along.cross(lateral);

    Eigen::Isometry3d measured = Eigen::Isometry3d::Identity();
    measured.translation() = (1.0 + scale * o.scale_error) * t +
                             scale * (o.along_sd_m * n[0] * along + o.across_sd_m * (n[1] * lateral + n[2] * vertical));
    const double yaw = scale * (o.yaw_bias_deg + o.yaw_random_walk_deg * n[3]) * kDegToRad;
    const double tilt = scale * o.tilt_random_walk_deg * kDegToRad;
    measured.linear() = rotationFromAngles(tilt * n[4], tilt * n[5], yaw) * D.linear();
    out[k] = out[k - 1] * measured;
  }
  return out;
}

// A loop-closing SLAM's error: scale and rotation errors that are
// Ornstein-Uhlenbeck processes in the distance driven (they change over
// correlation_length_m and stay near their sd; the scale is wrong from the
// start, the rotation starts exact), a position error that accumulates the
// motion as the rotated, scaled estimate sees it and is pulled back toward
// zero over bound_length_m (what loop closures and global constraints do),
// and white jitter on top.
std::vector<Eigen::Isometry3d> slamPoses(const std::vector<Eigen::Isometry3d>& truth, const SlamErrorSettings& m,
                                         double scale, Rng& rng) {
  std::vector<Eigen::Isometry3d> out(truth.size());
  out[0] = truth[0];
  const double tilt_sd = scale * m.tilt_sd_deg * kDegToRad;
  const std::array<double, 3> angle_sd = {tilt_sd, tilt_sd, scale * m.heading_sd_deg * kDegToRad};
  const double scale_sd = scale * m.scale_sd;
  std::array<double, 3> angles{};  // roll, pitch, yaw errors (rad), world frame about the sensor
  double scale_error = scale_sd * rng.normal();
  Eigen::Vector3d position_error = Eigen::Vector3d::Zero();
  for (size_t k = 1; k < truth.size(); ++k) {
    const auto n = normals<13>(rng);
    const Eigen::Vector3d step = truth[k].translation() - truth[k - 1].translation();
    const double distance = step.norm();

    const double a = std::exp(-distance / m.correlation_length_m);
    const double innovation = std::sqrt(std::max(0.0, 1.0 - a * a));
    for (size_t i = 0; i < 3; ++i) angles[i] = a * angles[i] + angle_sd[i] * innovation * n[i];
    scale_error = a * scale_error + scale_sd * innovation * n[12];
    const Eigen::Matrix3d R_error = rotationFromAngles(angles[0], angles[1], angles[2]);

    const double pull = std::exp(-distance / m.bound_length_m);
    position_error = pull * position_error + (R_error - Eigen::Matrix3d::Identity()) * step + scale_error * step +
                     scale * m.drift_sd_m * Eigen::Vector3d(n[3], n[4], n[5]);

    const double jitter = scale * m.jitter_deg * kDegToRad;
    Eigen::Isometry3d reported = Eigen::Isometry3d::Identity();
    reported.linear() = rotationFromAngles(jitter * n[9], jitter * n[10], jitter * n[11]) * R_error *
                        truth[k].linear();
    reported.translation() =
        truth[k].translation() + position_error + scale * m.jitter_sd_m * Eigen::Vector3d(n[6], n[7], n[8]);
    out[k] = reported;
  }
  return out;
}

}  // namespace

const char* poseErrorKindName(PoseErrorKind kind) {
  switch (kind) {
    case PoseErrorKind::None:
      return "none";
    case PoseErrorKind::Slam:
      return "slam";
    case PoseErrorKind::Odometry:
      return "odometry";
  }
  return "none";
}

PoseErrorKind parsePoseErrorKind(const std::string& name) {
  for (PoseErrorKind k : {PoseErrorKind::None, PoseErrorKind::Slam, PoseErrorKind::Odometry})
    if (name == poseErrorKindName(k)) return k;
  throw std::invalid_argument("unknown pose error '" + name + "' (valid: none, slam, odometry)");
}

std::vector<Eigen::Isometry3d> reportedSensorPoses(const std::vector<Eigen::Isometry3d>& ground_truth,
                                                   const PoseErrorSettings& settings, uint64_t seed) {
  validate(settings);
  if (ground_truth.empty() || settings.kind == PoseErrorKind::None) return ground_truth;
  Rng rng(mixSeed(seed, kPoseErrorStream));
  if (settings.kind == PoseErrorKind::Odometry)
    return odometryPoses(ground_truth, settings.odometry, settings.scale, rng);
  return slamPoses(ground_truth, settings.slam, settings.scale, rng);
}

std::string describePoseError(const PoseErrorSettings& s) {
  std::ostringstream os;
  os << poseErrorKindName(s.kind);
  if (s.kind == PoseErrorKind::Odometry) {
    const auto& o = s.odometry;
    os << ": per scan " << o.along_sd_m << " m along, " << o.across_sd_m << " m across, yaw random walk "
       << o.yaw_random_walk_deg << " deg, yaw bias " << o.yaw_bias_deg << " deg, tilt random walk "
       << o.tilt_random_walk_deg << " deg; scale error " << o.scale_error;
  } else if (s.kind == PoseErrorKind::Slam) {
    const auto& m = s.slam;
    os << ": scale sd " << m.scale_sd << ", heading sd " << m.heading_sd_deg << " deg, tilt sd " << m.tilt_sd_deg
       << " deg over " << m.correlation_length_m << " m, drift " << m.drift_sd_m
       << " m per scan, bound " << m.bound_length_m << " m, jitter " << m.jitter_sd_m << " m / " << m.jitter_deg
       << " deg per scan";
  }
  if (s.kind != PoseErrorKind::None && s.scale != 1.0) os << "; all magnitudes x" << s.scale;
  return os.str();
}

}  // namespace cndt::sim
