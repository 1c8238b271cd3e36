#include "cndt_octomap/io/PcdSource.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "FileAccess.h"
#include "FolderListing.h"
#include "PcdHeader.h"
#include "ScanAssembly.h"
#include "cndt_octomap/Errors.h"

namespace cndt::io {
namespace {

namespace fs = std::filesystem;

// Where one field's first value lives in a point record, and its type.
struct FieldAccess {
  size_t offset = 0;
  uint8_t datatype = 0;
};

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

// The field called `name`, checked to lie inside the point record, or nothing.
bool findField(const pcl::PCLPointCloud2& cloud, const std::string& name, const std::string& path,
               FieldAccess& out) {
  for (const auto& field : cloud.fields) {
    if (field.name != name) continue;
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

}  // namespace

PcdSource::PcdSource(const std::string& path, const SourceOptions& options) : path_(path), options_(options) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "does not exist");
  folder_ = fs::is_directory(path, ec);
  if (folder_) {
    const fs::path nested = fs::path(path) / "pcd";
    const fs::path folder = fs::is_directory(nested, ec) ? nested : fs::path(path);
    for (const auto& f : detail::listFilesWithSuffix(folder, ".pcd")) files_.push_back(f.string());
    if (files_.empty()) throw InputError(folder.string(), "holds no .pcd files");
  } else {
    detail::regularFileSize(path);
    files_.push_back(path);
  }
  if (options.use_labels) {
    const std::string& first = files_.front();
    has_labels_ = detail::readPcdHeader(first, detail::regularFileSize(first)).hasField("label");
  }
}

Scan PcdSource::read(size_t i) const {
  if (i >= files_.size())
    throw std::out_of_range("PcdSource::read: index " + std::to_string(i) + " of " +
                            std::to_string(files_.size()) + " files");
  const std::string& path = files_[i];
  const auto header = detail::readPcdHeader(path, detail::regularFileSize(path));
  if (header.data == detail::PcdHeader::Data::Ascii) detail::checkPcdAsciiRows(path, header);

  pcl::PCLPointCloud2 cloud;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int version = 0;
  int status = -1;
  try {
    pcl::PCDReader reader;
    status = reader.read(path, cloud, origin, orientation, version);
  } catch (const std::exception& e) {
    throw InputError(path, std::string("PCL could not read it: ") + e.what());
  }
  if (status < 0) throw InputError(path, "PCL could not read it as a PCD file (malformed or truncated data)");

  const size_t n = static_cast<size_t>(cloud.width) * cloud.height;
  if (n != header.points || cloud.data.size() < n * cloud.point_step)
    throw InputError(path, "PCL read " + std::to_string(cloud.data.size()) + " bytes for " +
                               std::to_string(header.points) + " points: the data is truncated");
  FieldAccess fx, fy, fz, flabel;
  if (!findField(cloud, "x", path, fx) || !findField(cloud, "y", path, fy) || !findField(cloud, "z", path, fz))
    throw InputError(path, "has no x/y/z fields");
  const bool labelled = options_.use_labels && findField(cloud, "label", path, flabel);

  const Eigen::Isometry3d T_world_sensor = options_.pose == SourceOptions::Pose::Identity
                                               ? Eigen::Isometry3d::Identity()
                                               : viewpointPose(origin, orientation, path);
  Scan scan = detail::beginScan(path, i, T_world_sensor, n, labelled);
  for (size_t k = 0; k < n; ++k) {
    const uint8_t* record = cloud.data.data() + k * cloud.point_step;
    const double x = valueAt(record, fx), y = valueAt(record, fy), z = valueAt(record, fz);
    if (labelled)
      detail::addWorldPoint(scan, x, y, z, labelValue(valueAt(record, flabel), path, k));
    else
      detail::addWorldPoint(scan, x, y, z);
  }
  return scan;
}

std::string PcdSource::describe() const {
  return std::string(folder_ ? "PCD folder " : "PCD file ") + path_ + " (" + std::to_string(files_.size()) +
         (files_.size() == 1 ? " scan, " : " scans, ") + (has_labels_ ? "labels" : "no labels") + "; " +
         (options_.pose == SourceOptions::Pose::Identity ? "identity poses" : "world-frame points, VIEWPOINT poses") +
         ")";
}

}  // namespace cndt::io
