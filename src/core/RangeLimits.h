#pragma once
// The range limits of NdtSensorModel in OctoMap mode. OctoMap's own update
// knows only a maximum range (rays of farther points clear free space up to
// it); the minimum range is applied before it, so that both limits mean the
// same in every mode. (The NDT modes apply both in the scan-local grid.)

#include <octomap/Pointcloud.h>

#include <cstdint>
#include <vector>

#include "cndt_octomap/SensorModel.h"

namespace cndt::detail {

/// OcTree's maxrange for a scan: a positive `maxrange` argument, else the
/// model's maximum range, -1 (none) where that is infinite.
double octoMapMaxRange(double maxrange, const NdtSensorModel& model);

/// Copies the points at least `min_range_m` from `origin` (and their labels,
/// where `labels` is given) into `kept`; returns how many were closer.
size_t keepPointsFromRange(const octomap::Pointcloud& points, const uint32_t* labels,
                           const octomap::point3d& origin, double min_range_m, octomap::Pointcloud& kept,
                           std::vector<uint32_t>* kept_labels);

/// Points farther than `max_range_m` from `origin` (0 for max_range_m <= 0).
size_t countPointsBeyond(const octomap::Pointcloud& points, const octomap::point3d& origin,
                         double max_range_m);

}  // namespace cndt::detail
