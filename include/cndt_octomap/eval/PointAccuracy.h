#pragma once
// Static and dynamic accuracy, point-wise, by the cell rule on this
// project's former ground truth: every labelled point of the sequence, in
// the world frame, is kept if the map keeps it (isPointKept: an occupied
// cell contains it). Scoring.h has the DynamicMap Benchmark's own rule
// (Zhang et al. 2023: an output point within 5 cm, points within 50 m,
// classes 0 and 1 static) and the cell rule on that ground truth.
//   SA = kept static points / static points
//   DA = removed dynamic points / dynamic points
//   AA = sqrt(SA * DA)
// Dynamic points are those of SemanticKITTI's moving classes (252-259);
// static points are all other labelled points. Unlabelled (0) and outlier
// (1) points belong to neither, and points outside the sensor model's range
// limits never reached the map, so they are not counted either.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/Pointcloud.h>

#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::eval {

struct AccuracySettings {
  /// Points closer to the scan's origin are not counted (m); the map's
  /// NdtSensorModel::min_range_m is the natural choice.
  double min_range_m = 2.5;
  /// Points farther are not counted (m); NdtSensorModel::max_range_m.
  double max_range_m = 120.0;
  /// Threads for the point look-ups (>= 1); the counts do not depend on it.
  unsigned threads = 1;
};

struct AccuracyCounts {
  size_t static_points = 0;
  size_t static_kept = 0;
  size_t dynamic_points = 0;
  size_t dynamic_removed = 0;

  /// SA in [0, 1]; 0 when there are no static points.
  double staticAccuracy() const {
    return static_points ? static_cast<double>(static_kept) / static_cast<double>(static_points) : 0.0;
  }
  /// DA in [0, 1]; 0 when there are no dynamic points.
  double dynamicAccuracy() const {
    return dynamic_points ? static_cast<double>(dynamic_removed) / static_cast<double>(dynamic_points) : 0.0;
  }
  /// AA = sqrt(SA * DA).
  double associatedAccuracy() const { return std::sqrt(staticAccuracy() * dynamicAccuracy()); }

  AccuracyCounts& operator+=(const AccuracyCounts& o) {
    static_points += o.static_points;
    static_kept += o.static_kept;
    dynamic_points += o.dynamic_points;
    dynamic_removed += o.dynamic_removed;
    return *this;
  }
};

/// Counts one scan's points against the map: points (world frame) with
/// their labels (SemanticKITTI encoding) and the scan's origin (for the
/// range limits). Sum the counts of every scan of the sequence for SA/DA.
/// Throws std::invalid_argument if the sizes differ or threads is 0.
AccuracyCounts countPointAccuracy(const ClusteredNdtOcTree& map, const octomap::Pointcloud& points,
                                  const std::vector<uint32_t>& labels, const octomap::point3d& origin,
                                  const AccuracySettings& settings = {});

}  // namespace cndt::eval
