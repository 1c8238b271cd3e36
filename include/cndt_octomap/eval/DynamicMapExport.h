#pragma once
// A labelled sequence written in the DynamicMap Benchmark's layout (Zhang et
// al. 2023), so that its methods (DUFOMap, ...) and this project run on the
// same input and are scored by the same code:
//
//   DIR/pcd/NNNNNN.pcd   one scan: world-frame points x y z [label], VIEWPOINT
//                        = the sensor pose (tx ty tz qw qx qy qz)
//   DIR/gt_cloud.pcd     the ground truth: x y z intensity label, intensity 1
//                        for dynamic points (classes 252-259), 0 for static
//
// The ground truth is the scans' points that eval::addGroundTruth takes
// (within gt_max_range_m of their scan's sensor, inside the mask when the
// scan has one): the definition `cndt eval dynamic` scores. The scans may be
// cropped to the mask and a range (the benchmark's camera-view form) or kept
// whole (then only the ground truth is restricted).

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include <octomap/Pointcloud.h>

#include "cndt_octomap/eval/Scoring.h"

namespace cndt::eval {

struct DynamicMapExportSettings {
  GroundTruthRule ground_truth;  ///< which points are ground truth (50 m, every class)
  bool crop_to_mask = false;     ///< scans keep only the points whose mask is 1
  double scan_max_range_m = 0.0; ///< scans keep only points within this of the sensor (m); 0: all
  bool labels = true;            ///< write the label field into the scans (the map update may use it)
};

class DynamicMapExporter {
 public:
  /// Creates DIR/pcd. Throws cndt::FileError when it cannot.
  DynamicMapExporter(std::string folder, DynamicMapExportSettings settings);

  /// Writes the next scan (points in the world frame, SemanticKITTI labels
  /// or empty, mask or empty) as pcd/NNNNNN.pcd and keeps its ground truth.
  /// Throws std::invalid_argument for size mismatches, cndt::FileError.
  void addScan(const octomap::Pointcloud& points, const std::vector<uint32_t>& labels,
               const std::vector<uint8_t>& mask, const Eigen::Isometry3d& T_world_sensor);

  /// Writes gt_cloud.pcd and removes pcd/NNNNNN.pcd files left over from a
  /// longer earlier export into the same folder.
  void finish();

  size_t scans() const { return scans_; }
  size_t pointsWritten() const { return points_written_; }
  const GroundTruthCloud& groundTruth() const { return gt_; }

 private:
  std::string folder_;
  DynamicMapExportSettings settings_;
  GroundTruthCloud gt_;
  size_t scans_ = 0;
  size_t points_written_ = 0;
};

}  // namespace cndt::eval
