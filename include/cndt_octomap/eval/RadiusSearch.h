#pragma once
// Is there a point of a cloud within r of a query point? The question the
// DynamicMap Benchmark asks of every ground-truth point (r = 5 cm: kept when
// the method's output holds a point that close). A voxel hash with cells of
// edge r: the points are sorted by cell, each occupied cell maps to its run
// of points, and a query looks at the 27 cells around its own (its own
// first, where a point of the output that is the query itself lies).
//
// Limits: cell coordinates are 32-bit, so |coordinate| / r must stay below
// 2^31 (107 000 km at 5 cm); a cloud holds at most 2^32 - 1 points.

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include <octomap/Pointcloud.h>

namespace cndt::eval {

class RadiusSearch {
 public:
  /// Throws std::invalid_argument unless radius_m is finite and > 0.
  explicit RadiusSearch(double radius_m);

  /// Adds points (world frame) before build(). Throws std::invalid_argument
  /// for a point beyond the coordinate limit, std::logic_error after build().
  void add(const octomap::Pointcloud& points);
  void add(const octomap::point3d& point);
  /// Sorts the points into their cells; queries need it.
  void build();

  /// Whether a point lies within radius() of `query` (distance <= radius).
  /// Throws std::logic_error before build().
  bool anyWithin(const octomap::point3d& query) const;
  /// The same for every query: 1 where a point is within radius(), in the
  /// queries' order; the result does not depend on `threads` (>= 1).
  std::vector<uint8_t> anyWithin(const octomap::Pointcloud& queries, unsigned threads = 1) const;

  double radius() const { return radius_; }
  size_t size() const { return points_.size(); }

 private:
  /// An empty slot has x == kEmpty, which no cell coordinate takes.
  static constexpr int32_t kEmpty = std::numeric_limits<int32_t>::min();
  struct Cell {
    int32_t x = kEmpty, y = 0, z = 0;
    uint32_t begin = 0, end = 0;  ///< the cell's run in points_
  };
  std::array<int32_t, 3> cellOf(double x, double y, double z) const;
  const Cell* find(int32_t x, int32_t y, int32_t z) const;

  double radius_;
  double inverse_;
  std::vector<std::array<float, 3>> points_;
  std::vector<Cell> table_;  ///< open addressing, size a power of two
  uint64_t slot_mask_ = 0;
  bool built_ = false;
};

}  // namespace cndt::eval
