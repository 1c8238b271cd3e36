#include "cndt_octomap/io/PointCloudPcd.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstring>
#include <ostream>
#include <stdexcept>

#include "PcdFields.h"
#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/Errors.h"

namespace cndt::io {

void writePointCloudPcd(const std::string& path, const PointCloudData& c) {
  const size_t n = c.points.size();
  if ((!c.intensity.empty() && c.intensity.size() != n) || (!c.labels.empty() && c.labels.size() != n))
    throw std::invalid_argument("writePointCloudPcd: " + std::to_string(n) + " points but " +
                                std::to_string(c.intensity.size()) + " intensities and " +
                                std::to_string(c.labels.size()) + " labels");
  using F = pcl::PCLPointField;
  pcl::PCLPointCloud2 cloud;
  uint32_t step = 0;
  const auto field = [&](const char* name, uint8_t type) {
    F f;
    f.name = name;
    f.offset = step;
    f.datatype = type;
    f.count = 1;
    cloud.fields.push_back(f);
    step += 4;
  };
  field("x", F::FLOAT32);
  field("y", F::FLOAT32);
  field("z", F::FLOAT32);
  if (!c.intensity.empty()) field("intensity", F::FLOAT32);
  if (!c.labels.empty()) field("label", F::UINT32);
  cloud.width = static_cast<uint32_t>(n);
  cloud.height = 1;
  cloud.point_step = step;
  cloud.row_step = step * cloud.width;
  cloud.is_dense = true;

  std::vector<uint8_t> row(step);
  const Eigen::Vector3d t = c.viewpoint.translation();
  const Eigen::Vector4f origin(static_cast<float>(t.x()), static_cast<float>(t.y()), static_cast<float>(t.z()), 0.0f);
  const Eigen::Quaternionf orientation(Eigen::Quaterniond(c.viewpoint.rotation()).cast<float>());
  pcl::PCDWriter writer;
  writeFileAtomically(path, [&](std::ostream& os) {
    os << writer.generateHeaderBinary(cloud, origin, orientation) << "DATA binary\n";
    for (size_t i = 0; i < n; ++i) {
      const octomap::point3d& p = c.points[i];
      const float xyz[3] = {p.x(), p.y(), p.z()};
      std::memcpy(row.data(), xyz, 12);
      size_t at = 12;
      if (!c.intensity.empty()) {
        std::memcpy(row.data() + at, &c.intensity[i], 4);
        at += 4;
      }
      if (!c.labels.empty()) std::memcpy(row.data() + at, &c.labels[i], 4);
      os.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(step));
    }
    if (!os) throw FileError(path, "writing the PCD file failed");
  });
}

PointCloudData readPointCloudPcd(const std::string& path, const PcdFieldsRequired& required) {
  const detail::PclCloud read = detail::readPclCloud(path, true);
  const pcl::PCLPointCloud2& cloud = read.cloud;
  detail::FieldAccess fx, fy, fz, fi, fl;
  if (!detail::findField(cloud, "x", path, fx) || !detail::findField(cloud, "y", path, fy) ||
      !detail::findField(cloud, "z", path, fz))
    throw InputError(path, "has no x/y/z fields");
  const bool has_intensity = detail::findField(cloud, "intensity", path, fi);
  const bool has_labels = detail::findField(cloud, "label", path, fl);
  if (required.intensity && !has_intensity)
    throw InputError(path, "has no intensity field (a ground-truth cloud marks dynamic points with intensity 1)");
  if (required.labels && !has_labels) throw InputError(path, "has no label field");

  PointCloudData out;
  out.viewpoint = detail::viewpointPose(read.origin, read.orientation, path);
  out.points.reserve(read.points);
  if (has_intensity) out.intensity.reserve(read.points);
  if (has_labels) out.labels.reserve(read.points);
  for (size_t k = 0; k < read.points; ++k) {
    const uint8_t* record = cloud.data.data() + k * cloud.point_step;
    const double x = detail::valueAt(record, fx), y = detail::valueAt(record, fy), z = detail::valueAt(record, fz);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw InputError(path, "point " + std::to_string(k) + " is not finite");
    out.points.push_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    if (has_intensity) out.intensity.push_back(static_cast<float>(detail::valueAt(record, fi)));
    if (has_labels) out.labels.push_back(detail::labelValue(detail::valueAt(record, fl), path, k));
  }
  return out;
}

}  // namespace cndt::io
