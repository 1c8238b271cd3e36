#pragma once
// A SemanticKITTI / KITTI odometry sequence folder as a ScanSource:
//
//   DIR/velodyne/NNNNNN.bin   scans, sensor frame, taken in name order
//   DIR/labels/NNNNNN.label   optional, per scan (a scan without one has no labels)
//   DIR/poses.txt             camera pose of frame k on line k
//   DIR/calib.txt             optional; Tr = velodyne-to-camera (identity if absent)
//   MASKS/NNNNNN.bin          optional per-point masks (SourceOptions::mask_folder)
//
// World pose of scan k: inverse(Tr) * P_k * Tr. Frame numbers come from the
// file names, so a folder holding only 000964.bin takes line 964 of poses.txt.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "cndt_octomap/io/Scan.h"

namespace cndt::io {

class KittiSequence : public ScanSource {
 public:
  /// `folder` is the sequence folder itself (the one holding velodyne/).
  /// Reads poses.txt and calib.txt now; throws InputError if the folder or
  /// velodyne/ is missing or holds no .bin, if poses.txt is missing (unless
  /// options.pose is Identity), malformed or shorter than the frames need,
  /// or if calib.txt is malformed.
  explicit KittiSequence(const std::string& folder, const SourceOptions& options = {});

  size_t size() const override { return frames_.size(); }
  /// Scan i (0-based, name order); Scan::index is its frame number. Throws
  /// InputError for an odd-sized or empty .bin, a label file whose count
  /// differs from the scan's points, and (with a mask folder) a missing or
  /// malformed mask or one whose size differs from the scan's points.
  Scan read(size_t i) const override;
  /// True when labels are in use and at least one scan has a label file.
  bool hasLabels() const override { return labelled_frames_ > 0; }
  std::string describe() const override;

  /// LiDAR pose of scan i in the world frame (identity under Pose::Identity).
  const Eigen::Matrix4d& lidarPose(size_t i) const { return T_world_lidar_.at(i); }

 private:
  struct Frame {
    std::string bin;
    std::string label;  ///< empty when the scan has no label file (or labels are off)
    std::string mask;   ///< empty without a mask folder
    size_t number = 0;  ///< frame number from the file name
  };
  std::string folder_;
  std::vector<Frame> frames_;
  std::vector<Eigen::Matrix4d> T_world_lidar_;
  size_t labelled_frames_ = 0;
  std::string pose_note_;  ///< where the poses came from, for describe()

  /// Refuses a poses.txt with more lines than scans, unless velodyne/ shows
  /// it holds part of a sequence (numbered frames with a gap or not starting
  /// at 0) or `partial_sequence` says so.
  void checkPoseCount(const std::string& poses_path, size_t poses, bool numbered, bool partial_sequence) const;
};

}  // namespace cndt::io
