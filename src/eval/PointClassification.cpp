#include "cndt_octomap/eval/PointClassification.h"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "cndt_octomap/NdtMoments.h"

namespace cndt::eval {
namespace {

void checkSettings(const ClassifySettings& s) {
  if (s.threads == 0) throw std::invalid_argument("classifyPoints: threads must be >= 1");
  if (!(s.max_mahalanobis >= 0.0) || !std::isfinite(s.max_mahalanobis))
    throw std::invalid_argument("classifyPoints: max_mahalanobis must be a finite number >= 0 (0: off)");
  if (!(s.noise_floor_m >= 0.0) || !std::isfinite(s.noise_floor_m))
    throw std::invalid_argument("classifyPoints: noise_floor_m must be a finite number >= 0");
}

}  // namespace

bool isPointKept(const ClusteredNdtOcTree& map, const octomap::point3d& point, const ClassifySettings& settings) {
  const ClusteredNdtOcTreeNode* node = map.search(point);
  if (!node || !map.isNodeOccupied(node)) return false;
  if (settings.max_mahalanobis <= 0.0 || !node->hasGaussian()) return true;
  const NdtCell& cell = *node->payload();
  const Eigen::Vector3d d = Eigen::Vector3d(point.x(), point.y(), point.z()) - cell.moments.meanVector();
  Eigen::Matrix3d information = unpackSymmetric(cell.inverse_covariance);
  if (settings.noise_floor_m > 0.0) {
    // The cell keeps the inverse of its regularised covariance.
    const double n2 = settings.noise_floor_m * settings.noise_floor_m;
    information = (information.inverse() + n2 * Eigen::Matrix3d::Identity()).inverse();
  }
  const double d2 = d.dot(information * d);
  return d2 < settings.max_mahalanobis * settings.max_mahalanobis;
}

std::vector<uint8_t> classifyPoints(const ClusteredNdtOcTree& map, const octomap::Pointcloud& points,
                                    const ClassifySettings& settings) {
  checkSettings(settings);
  const size_t n = points.size();
  std::vector<uint8_t> kept(n, 0);
  const auto range = [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) kept[i] = isPointKept(map, points[i], settings) ? 1 : 0;
  };
  if (settings.threads == 1 || n < 8192) {
    range(0, n);
    return kept;
  }
  // Each point's decision is independent: any split gives the same vector.
  // No more than TBB runs: asking for more makes it warn on stderr.
  tbb::task_arena arena(std::max(1, std::min(static_cast<int>(settings.threads), tbb::info::default_concurrency())));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096),
                      [&](const tbb::blocked_range<size_t>& r) { range(r.begin(), r.end()); });
  });
  return kept;
}

}  // namespace cndt::eval
