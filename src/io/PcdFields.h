#pragma once
// Reading a PCD file with PCL, checked first by the project's own header
// parser, and the typed access to its fields: shared by the scan reader
// (PcdSource) and the cloud reader (PointCloudPcd).

#include <pcl/PCLPointCloud2.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <string>

namespace cndt::io::detail {

struct PclCloud {
  pcl::PCLPointCloud2 cloud;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  size_t points = 0;
};

/// The file read by PCL after readPcdHeader (and, for ascii data,
/// checkPcdAsciiRows) accepted it. Throws InputError naming the file.
PclCloud readPclCloud(const std::string& path, bool allow_empty = false);

/// Where one field's first value lives in a point record, and its type.
struct FieldAccess {
  size_t offset = 0;
  uint8_t datatype = 0;
};

/// The field called `name`, checked to lie inside the point record; false
/// when there is none. Throws InputError for an unsupported type.
bool findField(const pcl::PCLPointCloud2& cloud, const std::string& name, const std::string& path, FieldAccess& out);

/// The value of field `f` of the point record at `record`, as a double.
double valueAt(const uint8_t* record, const FieldAccess& f);

/// A label value as uint32, or InputError naming the point.
uint32_t labelValue(double v, const std::string& path, size_t point);

/// VIEWPOINT (origin, unit quaternion) as a pose; InputError if it is none.
Eigen::Isometry3d viewpointPose(const Eigen::Vector4f& origin, const Eigen::Quaternionf& orientation,
                                const std::string& path);

}  // namespace cndt::io::detail
