#include "cndt_octomap/sim/RayCaster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Narrows [t0, t1] to where o + t d lies in [lo, hi] along one axis.
bool clipAxis(double o, double d, double lo, double hi, double& t0, double& t1) {
  if (std::abs(d) < 1e-15) return o >= lo && o <= hi;
  double ta = (lo - o) / d, tb = (hi - o) / d;
  if (ta > tb) std::swap(ta, tb);
  t0 = std::max(t0, ta);
  t1 = std::min(t1, tb);
  return t0 < t1;
}

}  // namespace

SceneSnapshot::SceneSnapshot(GroundProfile ground, std::vector<WorldShape> shapes, const RayCasterSettings& settings)
    : ground_(std::move(ground)), shapes_(std::move(shapes)) {
  buildGrid(settings);
}

void SceneSnapshot::buildGrid(const RayCasterSettings& settings) {
  z_min_.resize(shapes_.size());
  z_max_.resize(shapes_.size());
  if (shapes_.empty()) return;
  // Bounds grown by a hair, so that a hit exactly on a shape's footprint
  // edge still finds the shape registered in that cell.
  constexpr double kPad = 1e-6;
  std::vector<Eigen::Vector2d> lo(shapes_.size()), hi(shapes_.size());
  Eigen::Vector2d world_lo = Eigen::Vector2d::Constant(kInf), world_hi = -world_lo;
  for (size_t i = 0; i < shapes_.size(); ++i) {
    const Eigen::Vector3d bmin = shapes_[i].boundsMin(), bmax = shapes_[i].boundsMax();
    lo[i] = bmin.head<2>() - Eigen::Vector2d::Constant(kPad);
    hi[i] = bmax.head<2>() + Eigen::Vector2d::Constant(kPad);
    // Heights go to floats rounded outwards.
    z_min_[i] = std::nextafter(static_cast<float>(bmin.z()), -std::numeric_limits<float>::infinity());
    z_max_[i] = std::nextafter(static_cast<float>(bmax.z()), std::numeric_limits<float>::infinity());
    world_lo = world_lo.cwiseMin(lo[i]);
    world_hi = world_hi.cwiseMax(hi[i]);
  }
  cell_ = settings.cell_size_m;
  const Eigen::Vector2d extent = world_hi - world_lo;
  for (;;) {
    nx_ = static_cast<long>(std::floor(extent.x() / cell_)) + 1;
    ny_ = static_cast<long>(std::floor(extent.y() / cell_)) + 1;
    if (static_cast<double>(nx_) * static_cast<double>(ny_) <= static_cast<double>(settings.max_cells)) break;
    cell_ *= 2.0;
  }
  grid_x0_ = world_lo.x();
  grid_y0_ = world_lo.y();

  auto cellRange = [&](size_t i, long& ix0, long& ix1, long& iy0, long& iy1) {
    ix0 = std::clamp(static_cast<long>(std::floor((lo[i].x() - grid_x0_) / cell_)), 0L, nx_ - 1);
    ix1 = std::clamp(static_cast<long>(std::floor((hi[i].x() - grid_x0_) / cell_)), 0L, nx_ - 1);
    iy0 = std::clamp(static_cast<long>(std::floor((lo[i].y() - grid_y0_) / cell_)), 0L, ny_ - 1);
    iy1 = std::clamp(static_cast<long>(std::floor((hi[i].y() - grid_y0_) / cell_)), 0L, ny_ - 1);
  };
  // Two passes (count, fill) into compressed rows.
  cell_start_.assign(static_cast<size_t>(nx_ * ny_) + 1, 0);
  for (size_t i = 0; i < shapes_.size(); ++i) {
    long ix0, ix1, iy0, iy1;
    cellRange(i, ix0, ix1, iy0, iy1);
    for (long iy = iy0; iy <= iy1; ++iy)
      for (long ix = ix0; ix <= ix1; ++ix) ++cell_start_[static_cast<size_t>(iy * nx_ + ix) + 1];
  }
  for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_items_.resize(cell_start_.back());
  std::vector<uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t i = 0; i < shapes_.size(); ++i) {
    long ix0, ix1, iy0, iy1;
    cellRange(i, ix0, ix1, iy0, iy1);
    for (long iy = iy0; iy <= iy1; ++iy)
      for (long ix = ix0; ix <= ix1; ++ix)
        cell_items_[fill[static_cast<size_t>(iy * nx_ + ix)]++] = static_cast<uint32_t>(i);
  }
}

void SceneSnapshot::testCell(size_t cell, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double z_lo,
                             double z_hi, double& best_t, int& best_shape) const {
  for (uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
    const uint32_t i = cell_items_[k];
    // Within this cell the ray spans [z_lo, z_hi]; a shape entirely above
    // or below cannot be hit here (if it is hit further on, the cell where
    // that happens tests it again).
    if (z_max_[i] < z_lo || z_min_[i] > z_hi) continue;
    double t;
    if (intersectRay(shapes_[i], o, d, best_t, t) && t < best_t) {
      best_t = t;
      best_shape = static_cast<int>(i);
    }
  }
}

RayHit SceneSnapshot::castRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range_m) const {
  double best_t = max_range_m;
  int best_shape = -1;
  const GroundHit ground_hit = ground_.intersect(o, d, max_range_m);
  if (ground_hit.hit) best_t = ground_hit.t;

  if (nx_ > 0) {
    // The part of the ray over the grid, up to the ground hit.
    double t0 = 0.0, t1 = best_t;
    const bool over_grid = clipAxis(o.x(), d.x(), grid_x0_, grid_x0_ + static_cast<double>(nx_) * cell_, t0, t1) &&
                           clipAxis(o.y(), d.y(), grid_y0_, grid_y0_ + static_cast<double>(ny_) * cell_, t0, t1);
    if (over_grid) {
      const Eigen::Vector3d start = o + t0 * d;
      long ix = std::clamp(static_cast<long>(std::floor((start.x() - grid_x0_) / cell_)), 0L, nx_ - 1);
      long iy = std::clamp(static_cast<long>(std::floor((start.y() - grid_y0_) / cell_)), 0L, ny_ - 1);
      // 2D DDA (Amanatides & Woo) with the 3D ray parameter.
      const long step_x = d.x() > 0.0 ? 1 : -1;
      const long step_y = d.y() > 0.0 ? 1 : -1;
      const double dx = std::abs(d.x()) < 1e-15 ? 0.0 : d.x();
      const double dy = std::abs(d.y()) < 1e-15 ? 0.0 : d.y();
      double t_next_x = dx == 0.0 ? kInf : (grid_x0_ + static_cast<double>(ix + (dx > 0.0 ? 1 : 0)) * cell_ - o.x()) / dx;
      double t_next_y = dy == 0.0 ? kInf : (grid_y0_ + static_cast<double>(iy + (dy > 0.0 ? 1 : 0)) * cell_ - o.y()) / dy;
      const double dt_x = dx == 0.0 ? kInf : cell_ / std::abs(dx);
      const double dt_y = dy == 0.0 ? kInf : cell_ / std::abs(dy);
      double t_enter = t0;
      for (;;) {
        const double t_leave = std::min(t_next_x, t_next_y);
        const double t_end = std::min(t_leave, best_t);
        const double za = o.z() + t_enter * d.z(), zb = o.z() + t_end * d.z();
        testCell(static_cast<size_t>(iy * nx_ + ix), o, d, std::min(za, zb), std::max(za, zb), best_t, best_shape);
        if (best_t <= t_leave) break;
        if (t_next_x < t_next_y) {
          ix += step_x;
          if (ix < 0 || ix >= nx_) break;
          t_enter = t_next_x;
          t_next_x += dt_x;
        } else {
          iy += step_y;
          if (iy < 0 || iy >= ny_) break;
          t_enter = t_next_y;
          t_next_y += dt_y;
        }
        if (t_enter >= best_t) break;
      }
    }
  }

  RayHit hit;
  if (best_shape >= 0) {
    const WorldShape& s = shapes_[static_cast<size_t>(best_shape)];
    hit.hit = true;
    hit.distance_m = best_t;
    hit.label = s.label;
    hit.reflectivity = s.reflectivity;
    hit.normal = surfaceNormal(s, o + best_t * d);
  } else if (ground_hit.hit) {
    const GroundBand& band = ground_.bands()[ground_hit.band];
    const Eigen::Vector3d p = o + ground_hit.t * d;
    hit.hit = true;
    hit.distance_m = ground_hit.t;
    hit.label = makeLabel(band.class_id, 0);
    hit.reflectivity = ground_.reflectivityAt(ground_hit.band, p.x(), p.y());
    hit.normal = ground_hit.normal;
  }
  return hit;
}

SceneSnapshot snapshotAt(const Scene& scene, size_t traversal, double time_s, const RayCasterSettings& settings) {
  std::vector<WorldShape> shapes;
  for (const auto& object : scene.objects) {
    const auto pose = object.poseAt(traversal, time_s);
    if (pose) placeObject(object, *pose, scene, shapes);
  }
  return SceneSnapshot(scene.ground, std::move(shapes), settings);
}

}  // namespace cndt::sim
