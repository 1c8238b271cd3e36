#pragma once
// Which points of the input the final map keeps: the one decision that
// `cndt clean`, `cndt eval` and every score built on them share. A point is
// kept when the leaf that contains it is occupied in the final map; unknown
// and free cells remove it. Labels never enter here: they act only through
// the map update.
//
// Optionally a point must also agree with its cell's NDT Gaussian: in a
// cell with a valid Gaussian it is kept only when its Mahalanobis distance
// to the Gaussian, sqrt((p - mu)^T Sigma^-1 (p - mu)) with the map's
// regularised covariance, is below a threshold. A car standing on the road
// shares cells with it; the road's flat Gaussian then keeps the road's
// points and drops the car's. Cells without a valid Gaussian (too few
// points) decide by occupancy alone.
//
// The Gaussian of a surface is thin (a road's is a few millimetres across);
// what a scan puts on it scatters by the sensor's noise and the residual
// pose error, a few centimetres. The gate therefore measures the distance
// with the covariance widened by a noise floor n: (Sigma + n^2 I).

#include <cstdint>
#include <vector>

#include <octomap/Pointcloud.h>

#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::eval {

struct ClassifySettings {
  /// Gaussian agreement: keep a point of a cell with a valid Gaussian only
  /// when its Mahalanobis distance is below this (in standard deviations);
  /// 0 turns the test off (occupancy alone, the default).
  double max_mahalanobis = 0.0;
  /// Noise floor n of the gate (m): Sigma + n^2 I is what the distance is
  /// measured with. 0: the map's regularised covariance as it is.
  double noise_floor_m = 0.0;
  /// Threads for the look-ups (>= 1); the result does not depend on it.
  unsigned threads = 1;

  /// The decision recommended with NdtSensorModel::cleaning(), which
  /// `cndt clean` and `cndt eval` use unless told otherwise: the gate at 3
  /// standard deviations with a 3 cm noise floor.
  static ClassifySettings recommended() {
    ClassifySettings s;
    s.max_mahalanobis = 3.0;
    s.noise_floor_m = 0.03;
    return s;
  }
};

/// The decision for one point (world frame).
bool isPointKept(const ClusteredNdtOcTree& map, const octomap::point3d& point, const ClassifySettings& settings = {});

/// The decision for every point (world frame): 1 kept, 0 removed, in the
/// points' order. Throws std::invalid_argument for threads 0 or a negative
/// or non-finite max_mahalanobis or noise_floor_m.
std::vector<uint8_t> classifyPoints(const ClusteredNdtOcTree& map, const octomap::Pointcloud& points,
                                    const ClassifySettings& settings = {});

}  // namespace cndt::eval
