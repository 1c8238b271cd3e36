#include "cndt_octomap/registration/ScanMatcher.h"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/NdtMoments.h"

namespace cndt::registration {
namespace {

// Centroids per block of the sums: fixed, so that the order of every
// floating-point addition is the same for any thread count.
constexpr size_t kBlock = 512;
// A re-association is due once the estimate has moved a centroid by more
// than this fraction of a cell since the last one.
constexpr double kRegatherFraction = 0.25;

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("ScanMatchSettings: " + what);
}

// ---- the scan as voxel centroids ---------------------------------------------------

struct Centroids {
  std::vector<Eigen::Vector3d> points;  // world frame, as given
  double max_range = 0.0;               // of the farthest centroid from the sensor
};

Centroids voxelCentroids(const octomap::Pointcloud& cloud, const Eigen::Vector3d& origin, double voxel,
                         double min_range, double max_range) {
  struct Sum {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double count = 0.0;
  };
  std::unordered_map<uint64_t, uint32_t> index;
  index.reserve(cloud.size() / 4 + 16);
  std::vector<Sum> sums;
  const double inv = 1.0 / voxel;
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d d(cloud[i].x() - origin.x(), cloud[i].y() - origin.y(), cloud[i].z() - origin.z());
    const double r = d.norm();
    if (!(r >= min_range && r <= max_range)) continue;
    // 21 bits an axis around the sensor: +-2^20 voxels is far beyond any range.
    uint64_t key = 0;
    for (int a = 0; a < 3; ++a)
      key |= static_cast<uint64_t>(static_cast<int64_t>(std::floor(d[a] * inv)) + (1 << 20)) << (21 * a);
    const auto [it, inserted] = index.try_emplace(key, static_cast<uint32_t>(sums.size()));
    if (inserted) sums.emplace_back();
    sums[it->second].sum += d;
    sums[it->second].count += 1.0;
  }
  // Insertion order follows the points' order: the same scan gives the same list.
  Centroids c;
  c.points.reserve(sums.size());
  for (const Sum& s : sums) {
    const Eigen::Vector3d local = s.sum / s.count;
    c.max_range = std::max(c.max_range, local.norm());
    c.points.push_back(origin + local);
  }
  return c;
}

// ---- associations: centroid -> Gaussians of the cells around it ----------------------

struct Pair {
  uint32_t centroid;
  Eigen::Vector3d mean;
  Eigen::Matrix3d information;  // (Sigma + sigma_l^2 I)^-1
};

struct CachedGaussian {
  Eigen::Vector3d mean;
  Eigen::Matrix3d information;
};

// The Gaussian of an occupied leaf with a valid one, widened by the level's
// inflation; false when the leaf has none.
bool inflatedGaussian(const ClusteredNdtOcTree& map, const ClusteredNdtOcTreeNode* node, double inflation2,
                      CachedGaussian& out) {
  if (!node || !node->hasGaussian() || !map.isNodeOccupied(node)) return false;
  const NdtCell& cell = *node->payload();
  // The cell keeps the regularised inverse; its inverse is the regularised covariance.
  const Eigen::Matrix3d covariance =
      unpackSymmetric(cell.inverse_covariance).inverse() + inflation2 * Eigen::Matrix3d::Identity();
  out.mean = cell.moments.meanVector();
  out.information = covariance.inverse();
  return out.information.allFinite();
}

// The up to eight leaves of the 2x2x2 block of cells nearest to x.
void associate(const ClusteredNdtOcTree& map, const Eigen::Vector3d& x, uint32_t centroid, double inflation2,
               std::unordered_map<const void*, int>& cache, std::vector<CachedGaussian>& cached,
               std::vector<Pair>& out) {
  octomap::OcTreeKey key;
  if (!map.coordToKeyChecked(octomap::point3d(float(x.x()), float(x.y()), float(x.z())), key)) return;
  const octomap::point3d centre = map.keyToCoord(key);
  int step[3];
  for (int a = 0; a < 3; ++a) step[a] = x[a] >= centre(a) ? 1 : -1;
  for (int corner = 0; corner < 8; ++corner) {
    octomap::OcTreeKey k = key;
    bool inside = true;
    for (int a = 0; a < 3; ++a) {
      if (!(corner & (1 << a))) continue;
      const int v = int(k[a]) + step[a];
      inside = inside && v >= 0 && v <= 0xFFFF;
      k[a] = static_cast<octomap::key_type>(v);
    }
    if (!inside) continue;
    const ClusteredNdtOcTreeNode* node = map.search(k);
    if (!node) continue;
    auto [it, inserted] = cache.try_emplace(static_cast<const void*>(node), -1);
    if (inserted) {
      CachedGaussian g;
      if (inflatedGaussian(map, node, inflation2, g)) {
        it->second = static_cast<int>(cached.size());
        cached.push_back(g);
      }
    }
    if (it->second >= 0) out.push_back({centroid, cached[size_t(it->second)].mean, cached[size_t(it->second)].information});
  }
}

// ---- the normal equations -------------------------------------------------------------

struct Sums {
  Matrix6d H = Matrix6d::Zero();
  Vector6d g = Vector6d::Zero();
  double score = 0.0;
  size_t matched = 0;  // centroids with at least one pair
};

// x' = R(dtheta) (x - o) + o + dt for the increment (dt, dtheta) about the
// sensor origin o: dx'/d(dt) = I, dx'/d(dtheta) = -[x - o]x at zero.
void accumulate(const std::vector<Pair>& pairs, const std::vector<Eigen::Vector3d>& moved,
                const Eigen::Vector3d& o, Sums& s) {
  uint32_t last = ~0u;
  for (const Pair& p : pairs) {
    const Eigen::Vector3d& x = moved[p.centroid];
    const Eigen::Vector3d e = x - p.mean;
    const Eigen::Vector3d Ae = p.information * e;
    const double m = e.dot(Ae);
    const double w = std::exp(-0.5 * m);
    if (p.centroid != last) {
      ++s.matched;
      last = p.centroid;
    }
    if (w < 1e-12) continue;
    s.score += w;
    const Eigen::Vector3d r = x - o;
    // J = [I, -[r]x]; J^T A J and J^T A e, written out in blocks.
    Eigen::Matrix3d skew;
    skew << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    const Eigen::Matrix3d A = p.information;
    const Eigen::Matrix3d AS = -A * skew;  // A * J_rot
    s.H.block<3, 3>(0, 0) += w * A;
    s.H.block<3, 3>(0, 3) += w * AS;
    s.H.block<3, 3>(3, 0) += w * AS.transpose();
    s.H.block<3, 3>(3, 3) += w * (-skew.transpose() * AS);
    s.g.head<3>() += w * Ae;
    s.g.tail<3>() += w * (-skew.transpose() * Ae);
  }
}

Eigen::Isometry3d incrementAbout(const Eigen::Vector3d& o, const Vector6d& delta) {
  const Eigen::Vector3d theta = delta.tail<3>();
  const double angle = theta.norm();
  const Eigen::Matrix3d R =
      angle > 0.0 ? Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = o + delta.head<3>() - R * o;
  return T;
}

template <class F>
void forBlocks(size_t blocks, unsigned threads, tbb::task_arena* arena, F&& f) {
  if (threads <= 1 || blocks <= 1) {
    for (size_t b = 0; b < blocks; ++b) f(b);
    return;
  }
  arena->execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, blocks, 1), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t b = r.begin(); b < r.end(); ++b) f(b);
    });
  });
}

}  // namespace

void ScanMatchSettings::validate() const {
  require(voxel_m >= 0.0 && std::isfinite(voxel_m), "voxel_m must be >= 0 (0: automatic)");
  require(min_range_m >= 0.0 && max_range_m > min_range_m, "need 0 <= min_range_m < max_range_m");
  require(coarse_inflation_m >= 0.0 && std::isfinite(coarse_inflation_m), "coarse_inflation_m must be >= 0");
  require(fine_inflation_m >= 0.0 && std::isfinite(fine_inflation_m), "fine_inflation_m must be >= 0");
  require(levels >= 1 && levels <= 10, "levels must be in 1..10");
  require(iterations_per_level >= 1 && iterations_per_level <= 100, "iterations_per_level must be in 1..100");
  require(tolerance_m > 0.0 && tolerance_rad > 0.0, "tolerances must be > 0");
  require(max_step_m > 0.0 && max_step_rad > 0.0, "max_step_m and max_step_rad must be > 0");
  require(threads >= 1, "threads must be >= 1");
}

ScanMatchSettings ScanMatchSettings::forMap(const ClusteredNdtOcTree& map) {
  ScanMatchSettings s;
  const NdtSensorModel& model = map.getSensorModel();
  s.min_range_m = std::max(s.min_range_m, model.min_range_m);
  s.max_range_m = std::min(s.max_range_m, model.max_range_m);
  if (!(s.max_range_m > s.min_range_m)) s.max_range_m = s.min_range_m + 1.0;
  s.threads = std::max(1u, map.getThreadCount());
  return s;
}

ScanMatchResult matchScan(const ClusteredNdtOcTree& map, const octomap::Pointcloud& world_points,
                          const Eigen::Vector3d& world_origin, const Eigen::Isometry3d& initial,
                          const ScanMatchSettings& settings) {
  settings.validate();
  ScanMatchResult result;
  result.correction = initial;
  if (map.size() == 0 || world_points.size() == 0) return result;

  const double resolution = map.getResolution();
  const double voxel = settings.voxel_m > 0.0 ? settings.voxel_m : std::max(0.5 * resolution, 0.3);
  const Centroids scan =
      voxelCentroids(world_points, world_origin, voxel, settings.min_range_m, settings.max_range_m);
  result.centroids = scan.points.size();
  if (scan.points.size() < settings.min_matched_centroids) return result;

  const size_t n = scan.points.size();
  const size_t blocks = (n + kBlock - 1) / kBlock;
  // More threads than the machine has add nothing (and make TBB warn).
  const unsigned threads = std::max(1u, std::min(settings.threads, unsigned(tbb::info::default_concurrency())));
  tbb::task_arena arena(static_cast<int>(threads));
  std::vector<std::vector<Pair>> pairs(blocks);
  std::vector<Sums> partial(blocks);
  std::vector<Eigen::Vector3d> moved(n);

  const double coarse = settings.coarse_inflation_m > 0.0 ? settings.coarse_inflation_m : 0.5 * resolution;
  Eigen::Isometry3d C = initial;
  Eigen::Isometry3d at_gather = C;
  bool posed = false;  // false until a level had a solvable system
  Sums total;
  for (unsigned level = 0; level < settings.levels; ++level) {
    const double t = settings.levels == 1 ? 1.0 : double(level) / double(settings.levels - 1);
    const double sigma = settings.levels == 1 ? settings.fine_inflation_m
                                              : coarse * std::pow(settings.fine_inflation_m / coarse, t);
    const double inflation2 = sigma * sigma;
    bool gather = true;
    for (unsigned it = 0; it < settings.iterations_per_level; ++it) {
      for (size_t i = 0; i < n; ++i) moved[i] = C * scan.points[i];
      if (gather) {
        forBlocks(blocks, threads, &arena, [&](size_t b) {
          std::unordered_map<const void*, int> cache;
          std::vector<CachedGaussian> cached;
          pairs[b].clear();
          for (size_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i)
            associate(map, moved[i], static_cast<uint32_t>(i), inflation2, cache, cached, pairs[b]);
        });
        at_gather = C;
        gather = false;
      }
      const Eigen::Vector3d o = C * world_origin;
      forBlocks(blocks, threads, &arena, [&](size_t b) {
        partial[b] = Sums{};
        accumulate(pairs[b], moved, o, partial[b]);
      });
      total = Sums{};
      for (const Sums& s : partial) {
        total.H += s.H;
        total.g += s.g;
        total.score += s.score;
        total.matched += s.matched;
      }
      ++result.iterations;
      if (total.matched < settings.min_matched_centroids) break;
      Matrix6d H = total.H;
      H.diagonal().array() += 1e-9 * std::max(1.0, H.trace() / 6.0);
      const Eigen::LDLT<Matrix6d> solver(H);
      if (solver.info() != Eigen::Success || !solver.isPositive()) break;
      const Vector6d delta = -solver.solve(total.g);
      if (!delta.allFinite()) break;
      posed = true;
      C = incrementAbout(o, delta) * C;
      // Moved far enough from the associations' pose: gather again.
      const Eigen::Isometry3d since = C * at_gather.inverse();
      const double moved_m = (since * o - o).norm() +
                             Eigen::AngleAxisd(since.linear()).angle() * scan.max_range;
      if (moved_m > kRegatherFraction * resolution) gather = true;
      if (delta.head<3>().norm() < settings.tolerance_m && delta.tail<3>().norm() < settings.tolerance_rad)
        break;
    }
  }
  result.matched_centroids = total.matched;
  result.score = total.score / double(n);
  const Eigen::Isometry3d step = C * initial.inverse();
  const Eigen::Vector3d o0 = initial * world_origin;
  result.step_m = (step * o0 - o0).norm();
  result.step_rad = Eigen::AngleAxisd(step.linear()).angle();
  result.accepted = posed && total.matched >= settings.min_matched_centroids && result.step_m <= settings.max_step_m &&
                    result.step_rad <= settings.max_step_rad;
  if (result.accepted) result.correction = C;
  return result;
}

}  // namespace cndt::registration
