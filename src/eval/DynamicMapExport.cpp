#include "cndt_octomap/eval/DynamicMapExport.h"

#include <filesystem>
#include <regex>
#include <stdexcept>

#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/KittiFormat.h"
#include "cndt_octomap/io/PointCloudPcd.h"

namespace cndt::eval {

namespace fs = std::filesystem;

DynamicMapExporter::DynamicMapExporter(std::string folder, DynamicMapExportSettings settings)
    : folder_(std::move(folder)), settings_(std::move(settings)) {
  std::error_code ec;
  fs::create_directories(fs::path(folder_) / "pcd", ec);
  if (ec || !fs::is_directory(fs::path(folder_) / "pcd"))
    throw FileError((fs::path(folder_) / "pcd").string(), "cannot create the folder: " + ec.message());
}

void DynamicMapExporter::addScan(const octomap::Pointcloud& points, const std::vector<uint32_t>& labels,
                                 const std::vector<uint8_t>& mask, const Eigen::Isometry3d& T_world_sensor) {
  if (!labels.empty() && labels.size() != points.size())
    throw std::invalid_argument("DynamicMapExporter: " + std::to_string(points.size()) + " points but " +
                                std::to_string(labels.size()) + " labels");
  if (!mask.empty() && mask.size() != points.size())
    throw std::invalid_argument("DynamicMapExporter: " + std::to_string(points.size()) + " points but a mask of " +
                                std::to_string(mask.size()));
  const Eigen::Vector3d t = T_world_sensor.translation();
  const octomap::point3d origin(static_cast<float>(t.x()), static_cast<float>(t.y()), static_cast<float>(t.z()));
  if (!labels.empty()) addGroundTruth(gt_, points, labels, origin, mask, settings_.ground_truth);

  io::PointCloudData scan;
  scan.viewpoint = T_world_sensor;
  const double max_r2 = settings_.scan_max_range_m > 0.0 ? settings_.scan_max_range_m * settings_.scan_max_range_m : -1.0;
  const bool write_labels = settings_.labels && !labels.empty();
  for (size_t i = 0; i < points.size(); ++i) {
    if (settings_.crop_to_mask && !mask.empty() && mask[i] != 1) continue;
    if (max_r2 >= 0.0) {
      const double dx = static_cast<double>(points[i].x()) - t.x(), dy = static_cast<double>(points[i].y()) - t.y(),
                   dz = static_cast<double>(points[i].z()) - t.z();
      if (dx * dx + dy * dy + dz * dz > max_r2) continue;
    }
    scan.points.push_back(points[i]);
    if (write_labels) scan.labels.push_back(labels[i]);
  }
  io::writePointCloudPcd((fs::path(folder_) / "pcd" / (io::kittiFrameName(scans_) + ".pcd")).string(), scan);
  points_written_ += scan.points.size();
  ++scans_;
}

void DynamicMapExporter::finish() {
  io::PointCloudData gt;
  gt.points = gt_.points;
  gt.intensity.reserve(gt_.size());
  for (uint8_t d : gt_.dynamic) gt.intensity.push_back(d ? 1.0f : 0.0f);
  gt.labels = gt_.labels;
  if (gt.labels.size() != gt.points.size()) gt.labels.clear();
  io::writePointCloudPcd((fs::path(folder_) / "gt_cloud.pcd").string(), gt);

  const std::regex frame("([0-9]{6})\\.pcd");
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(folder_) / "pcd", ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, m, frame) && std::stoul(m[1].str()) >= scans_) {
      fs::remove(entry.path(), ec);
      if (ec) throw FileError(entry.path().string(), "cannot remove a stale scan: " + ec.message());
    }
  }
}

}  // namespace cndt::eval
