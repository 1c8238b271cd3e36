#include "cndt_octomap/eval/BenchmarkScore.h"

#include <sstream>

#include "cndt_octomap/Errors.h"
#include "cndt_octomap/eval/RadiusSearch.h"
#include "cndt_octomap/io/PointCloudPcd.h"

namespace cndt::eval {

GroundTruthCloud readGroundTruthPcd(const std::string& path) {
  io::PcdFieldsRequired required;
  required.intensity = true;
  io::PointCloudData cloud = io::readPointCloudPcd(path, required);
  GroundTruthCloud gt;
  gt.dynamic.reserve(cloud.points.size());
  for (size_t i = 0; i < cloud.intensity.size(); ++i) {
    const float v = cloud.intensity[i];
    if (v != 0.0f && v != 1.0f) {
      std::ostringstream value;
      value << v;
      throw InputError(path, "intensity " + value.str() + " of point " + std::to_string(i) +
                                 " is not 0 (static) or 1 (dynamic): not a ground-truth cloud");
    }
    gt.dynamic.push_back(v == 1.0f ? 1 : 0);
  }
  gt.points = std::move(cloud.points);
  gt.labels = std::move(cloud.labels);
  return gt;
}

BenchmarkScore scoreOutputCloud(const GroundTruthCloud& gt, const octomap::Pointcloud& output, double radius_m,
                                unsigned threads) {
  RadiusSearch search(radius_m);
  search.add(output);
  search.build();
  const std::vector<uint8_t> kept = keptByNearbyOutput(search, gt, threads);
  BenchmarkScore score;
  score.counts = countAccuracy(gt, kept);
  score.objects = objectRemoval(gt, kept);
  score.output_points = output.size();
  return score;
}

}  // namespace cndt::eval
