#include "PcdFields.h"

#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstring>

#include "FileAccess.h"
#include "PcdHeader.h"
#include "cndt_octomap/Errors.h"

namespace cndt::io::detail {
namespace {

size_t datatypeBytes(uint8_t datatype) {
  using F = pcl::PCLPointField;
  switch (datatype) {
    case F::INT8: case F::UINT8: return 1;
    case F::INT16: case F::UINT16: return 2;
    case F::INT32: case F::UINT32: case F::FLOAT32: return 4;
    case F::INT64: case F::UINT64: case F::FLOAT64: return 8;
    default: return 0;
  }
}

template <typename T>
double load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return static_cast<double>(v);
}

}  // namespace

PclCloud readPclCloud(const std::string& path, bool allow_empty) {
  const auto header = readPcdHeader(path, regularFileSize(path), allow_empty);
  PclCloud out;
  if (header.points == 0) {
    // PCL refuses an empty cloud's data; the header says all there is.
    for (size_t i = 0; i < header.fields.size(); ++i) {
      pcl::PCLPointField f;
      f.name = header.fields[i];
      out.cloud.fields.push_back(f);
    }
    return out;
  }
  if (header.data == PcdHeader::Data::Ascii) checkPcdAsciiRows(path, header);
  int version = 0;
  int status = -1;
  try {
    pcl::PCDReader reader;
    status = reader.read(path, out.cloud, out.origin, out.orientation, version);
  } catch (const std::exception& e) {
    throw InputError(path, std::string("PCL could not read it: ") + e.what());
  }
  if (status < 0) throw InputError(path, "PCL could not read it as a PCD file (malformed or truncated data)");
  out.points = static_cast<size_t>(out.cloud.width) * out.cloud.height;
  if (out.points != header.points || out.cloud.data.size() < out.points * out.cloud.point_step)
    throw InputError(path, "PCL read " + std::to_string(out.cloud.data.size()) + " bytes for " +
                               std::to_string(header.points) + " points: the data is truncated");
  return out;
}

double valueAt(const uint8_t* record, const FieldAccess& f) {
  using F = pcl::PCLPointField;
  const uint8_t* p = record + f.offset;
  switch (f.datatype) {
    case F::INT8: return load<int8_t>(p);
    case F::UINT8: return load<uint8_t>(p);
    case F::INT16: return load<int16_t>(p);
    case F::UINT16: return load<uint16_t>(p);
    case F::INT32: return load<int32_t>(p);
    case F::UINT32: return load<uint32_t>(p);
    case F::INT64: return load<int64_t>(p);
    case F::UINT64: return load<uint64_t>(p);
    case F::FLOAT32: return load<float>(p);
    default: return load<double>(p);  // FLOAT64; others were refused in findField
  }
}

bool findField(const pcl::PCLPointCloud2& cloud, const std::string& name, const std::string& path,
               FieldAccess& out) {
  for (const auto& field : cloud.fields) {
    if (field.name != name) continue;
    if (cloud.point_step == 0) return true;  // an empty cloud: the field exists, there are no records
    const size_t bytes = datatypeBytes(field.datatype);
    if (bytes == 0) throw InputError(path, "field " + name + " has an unsupported type");
    if (field.offset + bytes > cloud.point_step) throw InputError(path, "field " + name + " lies outside its point");
    out.offset = field.offset;
    out.datatype = field.datatype;
    return true;
  }
  return false;
}

uint32_t labelValue(double v, const std::string& path, size_t point) {
  if (!(v >= 0) || v > 4294967295.0 || v != std::floor(v))
    throw InputError(path, "label of point " + std::to_string(point) + " is " + std::to_string(v) +
                               ", not a uint32 SemanticKITTI label");
  return static_cast<uint32_t>(v);
}

Eigen::Isometry3d viewpointPose(const Eigen::Vector4f& origin, const Eigen::Quaternionf& orientation,
                                const std::string& path) {
  const Eigen::Quaterniond q = orientation.cast<double>();
  const double norm = q.norm();
  if (!origin.head<3>().allFinite() || !std::isfinite(norm) || std::abs(norm - 1.0) > 1e-3)
    throw InputError(path, "VIEWPOINT is not a pose (tx ty tz qw qx qy qz with a unit quaternion)");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = origin.head<3>().cast<double>();
  return T;
}

}  // namespace cndt::io::detail
