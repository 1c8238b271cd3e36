#pragma once
// PCD point clouds as a ScanSource (read with PCL, which stays out of this
// header):
//   - one .pcd file;
//   - a folder of .pcd files, taken in name order;
//   - a folder holding pcd/ (the DynamicMap Benchmark layout).
// Points are taken as they are, in the world frame; the sensor pose is the
// file's VIEWPOINT (tx ty tz qw qx qy qz): origin = its translation,
// T_world_sensor = the whole pose. A uint32 field named "label" (any integer
// type, or integral floats) gives SemanticKITTI labels.
//
// Limit: the header, the data size and ascii rows are checked here before
// PCL reads a file, so malformed files fail without PCL noticing; only
// corrupt binary_compressed (LZF) data is found by PCL itself, which then
// prints a line to stderr (silencing it would change PCL's process-wide
// verbosity) before this reader throws its InputError.

#include <string>
#include <vector>

#include "cndt_octomap/io/Scan.h"

namespace cndt::io {

class PcdSource : public ScanSource {
 public:
  /// Throws InputError if `path` is missing, or is a folder with no .pcd
  /// files (in it or in its pcd/ folder).
  explicit PcdSource(const std::string& path, const SourceOptions& options = {});

  size_t size() const override { return files_.size(); }
  /// File i (name order); Scan::index = i. Throws InputError for a file that
  /// is not a PCD, is truncated, has no x/y/z fields, has no points, or a
  /// label that is not a non-negative integer. NaN points (organised clouds
  /// mark missing returns so) are skipped and counted. Under Pose::Identity
  /// the points are still used as stored, with the sensor at the origin.
  Scan read(size_t i) const override;
  /// Judged from the first file's header: a folder of one kind is assumed.
  bool hasLabels() const override { return has_labels_; }
  std::string describe() const override;

 private:
  std::string path_;
  std::vector<std::string> files_;
  SourceOptions options_;
  bool has_labels_ = false;
  bool folder_ = false;  ///< path_ is a folder (for describe())
};

}  // namespace cndt::io
