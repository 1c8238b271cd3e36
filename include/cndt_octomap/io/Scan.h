#pragma once
// One scan of a point-cloud log, in the world frame, as the map takes it.

#include <octomap/Pointcloud.h>
#include <octomap/octomap_types.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace cndt::io {

struct Scan {
  octomap::Pointcloud points;       ///< world frame, finite points only
  std::vector<uint32_t> labels;     ///< SemanticKITTI encoding; empty when the source has none
  octomap::point3d origin;          ///< sensor origin, world frame
  Eigen::Isometry3d T_world_sensor = Eigen::Isometry3d::Identity();
  std::string source;               ///< the file it came from, for messages
  size_t index = 0;                 ///< frame index within its source
  size_t skipped_nonfinite = 0;     ///< NaN/Inf points dropped while reading
  /// Per-point mask (1: score the point), one per point of `points`; empty
  /// unless SourceOptions::mask_folder named one.
  std::vector<uint8_t> mask;
};

/// How a source's poses and labels are used.
struct SourceOptions {
  bool use_labels = true;           ///< false: ignore label files/fields
  enum class Pose { FromSource, Identity } pose = Pose::FromSource;
  /// A folder of per-point masks (PointMask.h) read with every scan into
  /// Scan::mask; "" for none. SemanticKITTI sequences only.
  std::string mask_folder;
  /// A KITTI sequence folder whose velodyne/ holds the first scans of a
  /// longer sequence: poses.txt may have more lines than there are scans.
  /// Off, a poses.txt longer than a complete-looking velodyne/ (frames 0 to
  /// N-1, no gap) is refused: it most likely belongs to another sequence.
  bool partial_sequence = false;
};

/// A log of scans, read one at a time (a sequence can be far larger than
/// memory). read() throws cndt::InputError naming the file and the problem.
class ScanSource {
 public:
  virtual ~ScanSource() = default;
  virtual size_t size() const = 0;
  /// Scan i, 0 <= i < size(); an index out of range is a caller's bug and
  /// throws std::out_of_range.
  virtual Scan read(size_t i) const = 0;
  virtual bool hasLabels() const = 0;
  /// One line for progress output, e.g. "SemanticKITTI sequence DIR (101 scans, labels)".
  virtual std::string describe() const = 0;
};

/// Opens a log by what it is: a SemanticKITTI/KITTI sequence folder, a folder
/// of PCD files (DynamicMap Benchmark layout included), one .pcd file, an
/// OctoMap ScanGraph (.graph), a log2graph text log, or a plain x y z scan
/// (.dat, .txt, .xyz, optionally .bz2). Throws cndt::InputError.
std::unique_ptr<ScanSource> openScanSource(const std::string& path,
                                           const SourceOptions& options = {});

}  // namespace cndt::io
