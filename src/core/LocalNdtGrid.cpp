#include "cndt_octomap/LocalNdtGrid.h"

#include <algorithm>
#include <cmath>

#include "FlatKeyMap.h"

namespace cndt {
namespace {

constexpr int kCenter = 32768;

struct Accumulator {
  octomap::OcTreeKey key;
  uint32_t count = 0;
  // Sums of d = p - voxel centre: small numbers, so one pass stays exact
  // enough even far from the map origin.
  double sx = 0, sy = 0, sz = 0;
  double sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
  std::vector<std::pair<uint32_t, uint32_t>> labels;
};

bool toKey(double c, double inv_res, octomap::key_type& k) {
  const double scaled = std::floor(c * inv_res);
  if (!(scaled >= -kCenter && scaled < kCenter)) return false;  // also rejects NaN
  k = static_cast<octomap::key_type>(static_cast<int>(scaled) + kCenter);
  return true;
}

}  // namespace

LocalNdtGrid buildLocalNdtGrid(const octomap::Pointcloud& points, const uint32_t* labels,
                               const octomap::point3d& origin, double resolution,
                               const LocalGridLimits& limits) {
  LocalNdtGrid grid;
  const double inv_res = 1.0 / resolution;
  const double min_r2 = limits.min_range_m * limits.min_range_m;
  const bool limit_max = limits.max_range_m > 0.0;
  const double max_r2 = limits.max_range_m * limits.max_range_m;
  const double ox = origin.x(), oy = origin.y(), oz = origin.z();

  detail::FlatKeyMap<uint32_t> index(points.size() / 8 + 16);
  std::vector<Accumulator> acc;
  acc.reserve(points.size() / 8 + 16);

  for (size_t i = 0; i < points.size(); ++i) {
    const octomap::point3d& p = points[i];
    const double x = p.x(), y = p.y(), z = p.z();
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      ++grid.points_skipped;
      continue;
    }
    const double r2 = (x - ox) * (x - ox) + (y - oy) * (y - oy) + (z - oz) * (z - oz);
    if (r2 < min_r2 || (limit_max && r2 > max_r2)) {
      ++grid.points_skipped;
      continue;
    }
    octomap::OcTreeKey key;
    if (!toKey(x, inv_res, key[0]) || !toKey(y, inv_res, key[1]) || !toKey(z, inv_res, key[2])) {
      ++grid.points_skipped;
      continue;
    }
    uint32_t& slot = index[detail::packKey(key)];
    if (slot == 0) {
      acc.emplace_back();
      acc.back().key = key;
      slot = static_cast<uint32_t>(acc.size());  // 1-based: 0 means new
    }
    Accumulator& a = acc[slot - 1];
    const double dx = x - (key[0] - kCenter + 0.5) * resolution;
    const double dy = y - (key[1] - kCenter + 0.5) * resolution;
    const double dz = z - (key[2] - kCenter + 0.5) * resolution;
    ++a.count;
    a.sx += dx;
    a.sy += dy;
    a.sz += dz;
    a.sxx += dx * dx;
    a.sxy += dx * dy;
    a.sxz += dx * dz;
    a.syy += dy * dy;
    a.syz += dy * dz;
    a.szz += dz * dz;
    if (labels) {
      const uint32_t l = labels[i];
      auto it = std::find_if(a.labels.begin(), a.labels.end(),
                             [l](const auto& e) { return e.first == l; });
      if (it == a.labels.end())
        a.labels.emplace_back(l, 1u);
      else
        ++it->second;
    }
    ++grid.points_used;
  }

  grid.cells.resize(acc.size());
  for (size_t c = 0; c < acc.size(); ++c) {
    Accumulator& a = acc[c];
    LocalNdtCell& cell = grid.cells[c];
    cell.key = a.key;
    cell.count = a.count;
    const double n = a.count;
    const Eigen::Vector3d s(a.sx, a.sy, a.sz);
    const Eigen::Vector3d center((a.key[0] - kCenter + 0.5) * resolution,
                                 (a.key[1] - kCenter + 0.5) * resolution,
                                 (a.key[2] - kCenter + 0.5) * resolution);
    cell.mean = center + s / n;
    Eigen::Matrix3d sq;
    sq << a.sxx, a.sxy, a.sxz, a.sxy, a.syy, a.syz, a.sxz, a.syz, a.szz;
    cell.scatter = sq - s * s.transpose() / n;
    std::sort(a.labels.begin(), a.labels.end(), [](const auto& l, const auto& r) {
      return l.second != r.second ? l.second > r.second : l.first < r.first;
    });
    cell.labels = std::move(a.labels);
  }
  std::sort(grid.cells.begin(), grid.cells.end(),
            [](const LocalNdtCell& a, const LocalNdtCell& b) {
              return mortonCode(a.key) < mortonCode(b.key);
            });
  return grid;
}

}  // namespace cndt
