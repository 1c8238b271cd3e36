#include "cndt_octomap/io/PcdSource.h"

#include <pcl/PCLPointCloud2.h>

#include <filesystem>
#include <stdexcept>

#include "FileAccess.h"
#include "FolderListing.h"
#include "PcdFields.h"
#include "PcdHeader.h"
#include "ScanAssembly.h"
#include "cndt_octomap/Errors.h"

namespace cndt::io {

namespace fs = std::filesystem;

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
  const detail::PclCloud read = detail::readPclCloud(path);
  const pcl::PCLPointCloud2& cloud = read.cloud;
  const size_t n = read.points;
  detail::FieldAccess fx, fy, fz, flabel;
  if (!detail::findField(cloud, "x", path, fx) || !detail::findField(cloud, "y", path, fy) ||
      !detail::findField(cloud, "z", path, fz))
    throw InputError(path, "has no x/y/z fields");
  const bool labelled = options_.use_labels && detail::findField(cloud, "label", path, flabel);

  const Eigen::Isometry3d T_world_sensor = options_.pose == SourceOptions::Pose::Identity
                                               ? Eigen::Isometry3d::Identity()
                                               : detail::viewpointPose(read.origin, read.orientation, path);
  Scan scan = detail::beginScan(path, i, T_world_sensor, n, labelled);
  for (size_t k = 0; k < n; ++k) {
    const uint8_t* record = cloud.data.data() + k * cloud.point_step;
    const double x = detail::valueAt(record, fx), y = detail::valueAt(record, fy), z = detail::valueAt(record, fz);
    if (labelled)
      detail::addWorldPoint(scan, x, y, z, detail::labelValue(detail::valueAt(record, flabel), path, k));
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
