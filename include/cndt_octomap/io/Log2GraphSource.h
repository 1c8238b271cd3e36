#pragma once
// A log2graph text log (the input of OctoMap's log2graph tool) as a
// ScanSource:
//   NODE x y z roll pitch yaw    starts a scan taken from that pose
//   x y z                        a point of the current scan, in its frame
// Blank lines and everything after '#' are ignored; angles in radians,
// rotation = Rz(yaw) * Ry(pitch) * Rx(roll) as OctoMap's pose6d.

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "cndt_octomap/io/Scan.h"

namespace cndt::io {

class Log2GraphSource : public ScanSource {
 public:
  /// Reads the whole log once to check every line and index the NODE lines
  /// (no points are kept). Throws InputError with the line number for a
  /// malformed line or a point before the first NODE, and for a log with no
  /// NODE line. The file must be uncompressed (scans are read by seeking).
  explicit Log2GraphSource(const std::string& path, const SourceOptions& options = {});

  size_t size() const override { return nodes_.size(); }
  /// Scan i (NODE order); Scan::index = i. Throws InputError for a NODE
  /// without points.
  Scan read(size_t i) const override;
  bool hasLabels() const override { return false; }
  std::string describe() const override;

  /// The pose the i-th NODE line gives (also under Pose::Identity).
  const Eigen::Isometry3d& nodePose(size_t i) const { return nodes_.at(i).pose; }

 private:
  struct Node {
    uint64_t offset = 0;  ///< byte offset of the line after NODE
    size_t line = 0;      ///< line number of the NODE line
    size_t n_points = 0;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  };
  std::string path_;
  bool identity_poses_ = false;
  std::vector<Node> nodes_;
};

/// True when the first line of `path` that is neither blank nor a comment
/// starts with "NODE" (how openScanSource recognises a log2graph log).
bool looksLikeLog2Graph(const std::string& path);

}  // namespace cndt::io
