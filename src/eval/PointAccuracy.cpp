#include "cndt_octomap/eval/PointAccuracy.h"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "cndt_octomap/SemanticKittiLabels.h"
#include "cndt_octomap/eval/PointClassification.h"

namespace cndt::eval {
namespace {

constexpr uint16_t kUnlabelled = 0, kOutlier = 1;

AccuracyCounts countRange(const ClusteredNdtOcTree& map, const octomap::Pointcloud& points,
                          const std::vector<uint32_t>& labels, const octomap::point3d& origin, double min_r2,
                          double max_r2, size_t begin, size_t end) {
  AccuracyCounts c;
  for (size_t i = begin; i < end; ++i) {
    const uint16_t cls = labelClass(labels[i]);
    if (cls == kUnlabelled || cls == kOutlier) continue;
    const octomap::point3d& p = points[i];
    const double dx = static_cast<double>(p.x()) - origin.x(), dy = static_cast<double>(p.y()) - origin.y(),
                 dz = static_cast<double>(p.z()) - origin.z();
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (r2 < min_r2 || r2 > max_r2) continue;
    const bool kept = isPointKept(map, p);
    if (isMovingClass(cls)) {
      ++c.dynamic_points;
      c.dynamic_removed += !kept;
    } else {
      ++c.static_points;
      c.static_kept += kept;
    }
  }
  return c;
}

}  // namespace

AccuracyCounts countPointAccuracy(const ClusteredNdtOcTree& map, const octomap::Pointcloud& points,
                                  const std::vector<uint32_t>& labels, const octomap::point3d& origin,
                                  const AccuracySettings& settings) {
  if (labels.size() != points.size())
    throw std::invalid_argument("countPointAccuracy: " + std::to_string(points.size()) + " points but " +
                                std::to_string(labels.size()) + " labels");
  if (settings.threads == 0) throw std::invalid_argument("countPointAccuracy: threads must be >= 1");
  const double min_r2 = settings.min_range_m > 0.0 ? settings.min_range_m * settings.min_range_m : 0.0;
  const double max_r2 = settings.max_range_m * settings.max_range_m;
  const size_t n = points.size();
  if (settings.threads == 1 || n < 4096) return countRange(map, points, labels, origin, min_r2, max_r2, 0, n);
  // Integer counts: the sum is the same whatever the split.
  // No more than TBB runs: asking for more makes it warn on stderr.
  tbb::task_arena arena(std::max(1, std::min(static_cast<int>(settings.threads), tbb::info::default_concurrency())));
  return arena.execute([&] {
    return tbb::parallel_reduce(
        tbb::blocked_range<size_t>(0, n, 4096), AccuracyCounts{},
        [&](const tbb::blocked_range<size_t>& r, AccuracyCounts acc) {
          acc += countRange(map, points, labels, origin, min_r2, max_r2, r.begin(), r.end());
          return acc;
        },
        [](AccuracyCounts a, const AccuracyCounts& b) {
          a += b;
          return a;
        });
  });
}

}  // namespace cndt::eval
