#include "cndt_octomap/io/KittiSequence.h"

#include <filesystem>
#include <stdexcept>

#include "FolderListing.h"
#include "ScanAssembly.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/KittiFormat.h"
#include "cndt_octomap/io/PointMask.h"

namespace cndt::io {

namespace fs = std::filesystem;

KittiSequence::KittiSequence(const std::string& folder, const SourceOptions& options) : folder_(folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputError(folder, "is not a folder (expected a KITTI sequence folder)");
  const fs::path dir(folder);
  const fs::path velodyne = dir / "velodyne";
  if (!fs::is_directory(velodyne, ec))
    throw InputError(folder, "has no velodyne/ folder: not a KITTI sequence folder");
  const auto bins = detail::listFilesWithSuffix(velodyne, ".bin");
  if (bins.empty()) throw InputError(velodyne.string(), "holds no .bin scans");

  const fs::path labels = dir / "labels";
  if (!options.mask_folder.empty() && !fs::is_directory(options.mask_folder, ec))
    throw InputError(options.mask_folder, "is not a folder (expected a folder of per-point masks NNNNNN.bin)");
  const bool look_for_labels = options.use_labels && fs::is_directory(labels, ec);
  bool all_numbered = true;
  for (size_t i = 0; i < bins.size(); ++i) {
    Frame frame;
    frame.bin = bins[i].string();
    const std::string stem = bins[i].stem().string();
    const auto number = detail::frameNumberFromStem(stem);
    all_numbered = all_numbered && number.has_value();
    frame.number = number.value_or(i);
    if (look_for_labels) {
      const fs::path label = labels / (stem + ".label");
      if (fs::is_regular_file(label, ec)) {
        frame.label = label.string();
        ++labelled_frames_;
      }
    }
    if (!options.mask_folder.empty()) frame.mask = (fs::path(options.mask_folder) / (stem + ".bin")).string();
    frames_.push_back(std::move(frame));
  }
  // Names that are not frame numbers say nothing about poses.txt lines:
  // fall back to the position in name order for all of them.
  if (!all_numbered)
    for (size_t i = 0; i < frames_.size(); ++i) frames_[i].number = i;

  if (options.pose == SourceOptions::Pose::Identity) {
    T_world_lidar_.assign(frames_.size(), Eigen::Matrix4d::Identity());
    pose_note_ = "identity poses";
    return;
  }
  const std::string poses_path = (dir / "poses.txt").string();
  if (!fs::exists(poses_path, ec))
    throw InputError(poses_path, "does not exist: the sequence has no poses (use identity poses to read "
                                 "the scans in their sensor frames)");
  const auto camera_poses = readKittiPoses(poses_path);
  const std::string calib_path = (dir / "calib.txt").string();
  Eigen::Matrix4d Tr = Eigen::Matrix4d::Identity();
  if (fs::exists(calib_path, ec)) {
    Tr = readKittiCalib(calib_path).Tr;
    pose_note_ = "poses from poses.txt, Tr from calib.txt";
  } else {
    pose_note_ = "poses from poses.txt; no calib.txt, so Tr = identity (poses taken as LiDAR poses)";
  }
  checkPoseCount(poses_path, camera_poses.size(), all_numbered, options.partial_sequence);
  for (const Frame& frame : frames_) {
    if (frame.number >= camera_poses.size())
      throw InputError(poses_path, "has " + std::to_string(camera_poses.size()) + " poses but the sequence has " +
                                       std::to_string(frames_.size()) + " scans (frame " +
                                       fs::path(frame.bin).filename().string() + " needs line " +
                                       std::to_string(frame.number + 1) + ")");
    T_world_lidar_.push_back(lidarPoseFromCameraPose(camera_poses[frame.number], Tr));
  }
}

void KittiSequence::checkPoseCount(const std::string& poses_path, size_t poses, bool numbered,
                                   bool partial_sequence) const {
  if (poses <= frames_.size() || frames_.empty()) return;  // fewer: the frame loop names the first one short
  const std::string counts = "has " + std::to_string(poses) + " poses but " + (fs::path(folder_) / "velodyne").string() +
                             " has " + std::to_string(frames_.size()) + " scans";
  if (!numbered)
    throw InputError(poses_path, counts + ", whose names are not frame numbers (scans take the poses in name "
                                          "order, so the counts must match)");
  // Frames 0 to N-1 without a gap look like a whole sequence; a gap or a
  // first frame above 0 shows a partial copy, which takes its lines by
  // frame number.
  bool complete_looking = true;
  for (size_t i = 0; i < frames_.size(); ++i) complete_looking = complete_looking && frames_[i].number == i;
  if (complete_looking && !partial_sequence)
    throw InputError(poses_path, counts + " (" + fs::path(frames_.front().bin).filename().string() + " to " +
                                     fs::path(frames_.back().bin).filename().string() +
                                     "): the poses are of another sequence, or velodyne/ holds only the first "
                                     "scans of this one (then open it as a partial sequence)");
}

Scan KittiSequence::read(size_t i) const {
  if (i >= frames_.size())
    throw std::out_of_range("KittiSequence::read: index " + std::to_string(i) + " of " +
                            std::to_string(frames_.size()) + " scans");
  const Frame& frame = frames_[i];
  const auto points = readKittiBin(frame.bin);
  std::vector<uint32_t> labels;
  if (!frame.label.empty()) labels = readKittiLabels(frame.label, static_cast<long long>(points.size()));
  std::vector<uint8_t> mask;
  if (!frame.mask.empty()) mask = readPointMask(frame.mask, static_cast<long long>(points.size()));

  Eigen::Isometry3d T_world_sensor;
  T_world_sensor.matrix() = T_world_lidar_[i];
  Scan scan = detail::beginScan(frame.bin, frame.number, T_world_sensor, points.size(), !labels.empty());
  if (labels.empty()) {
    for (const auto& p : points) detail::addSensorPoint(scan, p.x(), p.y(), p.z());
  } else {
    for (size_t k = 0; k < points.size(); ++k)
      detail::addSensorPoint(scan, points[k].x(), points[k].y(), points[k].z(), labels[k]);
  }
  if (!mask.empty()) {
    // Aligned with the points kept: non-finite ones were dropped with their entries.
    scan.mask.reserve(scan.points.size());
    for (size_t k = 0; k < points.size(); ++k)
      if (detail::isFinitePoint(points[k].x(), points[k].y(), points[k].z())) scan.mask.push_back(mask[k]);
  }
  return scan;
}

std::string KittiSequence::describe() const {
  std::string labels = "no labels";
  if (labelled_frames_ == frames_.size())
    labels = "labels";
  else if (labelled_frames_ > 0)
    labels = "labels for " + std::to_string(labelled_frames_) + " of them";
  const std::string masks = frames_.empty() || frames_.front().mask.empty()
                                ? ""
                                : "; masks from " + fs::path(frames_.front().mask).parent_path().string();
  return "SemanticKITTI sequence " + folder_ + " (" + std::to_string(frames_.size()) +
         (frames_.size() == 1 ? " scan, " : " scans, ") + labels + "; " + pose_note_ + masks + ")";
}

}  // namespace cndt::io
