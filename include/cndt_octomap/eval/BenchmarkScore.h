#pragma once
// The DynamicMap Benchmark's scoring of a method's output cloud against its
// gt_cloud.pcd, by its rule: a ground-truth point is kept when the output
// holds a point within 5 cm of it. The same code scores this project's
// `cndt clean` output and any other method's (DUFOMap's dufomap_output.pcd).

#include <string>
#include <vector>

#include <octomap/Pointcloud.h>

#include "cndt_octomap/eval/Scoring.h"

namespace cndt::eval {

/// gt_cloud.pcd: x y z intensity [label], intensity 1 for dynamic points and
/// 0 for static ones. Throws cndt::InputError naming the file when it is not
/// a readable PCD, has no intensity field, or an intensity other than 0 or 1.
GroundTruthCloud readGroundTruthPcd(const std::string& path);

struct BenchmarkScore {
  AccuracyCounts counts;
  std::vector<ObjectRemoval> objects;  ///< when the ground truth has labels
  size_t output_points = 0;
};

/// Scores `output` (world frame) against `gt`: kept when an output point
/// lies within radius_m. The counts do not depend on `threads`.
BenchmarkScore scoreOutputCloud(const GroundTruthCloud& gt, const octomap::Pointcloud& output, double radius_m = 0.05,
                                unsigned threads = 1);

}  // namespace cndt::eval
