#pragma once
// Whole point clouds as binary PCD files (PCL writes the header, the data
// goes through cndt::writeFileAtomically), and read back with every check of
// the PCD scan reader. The DynamicMap Benchmark's files are of this kind:
//   pcd/NNNNNN.pcd   one scan, world frame, VIEWPOINT = the sensor pose
//   gt_cloud.pcd     the ground truth, intensity 1 for dynamic points
//   <method>_output.pcd   a method's cleaned map

#include <octomap/Pointcloud.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace cndt::io {

struct PointCloudData {
  octomap::Pointcloud points;           ///< x y z (float32)
  std::vector<float> intensity;         ///< one per point, or empty: no intensity field
  std::vector<uint32_t> labels;         ///< one per point, or empty: no label field
  Eigen::Isometry3d viewpoint = Eigen::Isometry3d::Identity();  ///< VIEWPOINT (sensor pose)
};

/// Writes fields x y z [intensity] [label] as binary PCD, crash-safe.
/// Throws std::invalid_argument when intensity or labels are neither empty
/// nor one per point, cndt::FileError when the file cannot be written.
void writePointCloudPcd(const std::string& path, const PointCloudData& cloud);

struct PcdFieldsRequired {
  bool intensity = false;  ///< an InputError when the file has no intensity field
  bool labels = false;     ///< an InputError when it has no label field
};

/// Reads x y z and, when present, intensity and label (any numeric type;
/// labels must be non-negative integers). Points with a non-finite x, y or z
/// are an InputError (a cloud to score has no missing returns). A file of
/// 0 points reads as an empty cloud. Throws InputError naming the file.
PointCloudData readPointCloudPcd(const std::string& path, const PcdFieldsRequired& required = {});

}  // namespace cndt::io
