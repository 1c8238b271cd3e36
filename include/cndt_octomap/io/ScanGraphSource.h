#pragma once
// OctoMap's ScanGraph binary (.graph) as a ScanSource, parsed here with
// bounds checks: OctoMap's own reader trusts the counts in the file and
// crashes on a truncated one.
//
// Layout (little-endian; a "vector" is int32 3 then 3 float64, a
// "quaternion" is int32 4 then 4 float64 w x y z, a pose is a vector
// (translation) then a quaternion (rotation)):
//   uint32 n_nodes
//   n_nodes x { uint32 n_points, n_points x vector (node frame), pose, uint32 id }
//   uint32 n_edges
//   n_edges x { uint32 first_id, uint32 second_id, pose (constraint), float64 weight }
// World point = node pose * p; sensor origin = the pose's translation.

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "cndt_octomap/io/Scan.h"

namespace cndt::io {

class ScanGraphSource : public ScanSource {
 public:
  /// Checks the whole layout now (counts against the file size, vector
  /// markers, poses) without reading the points; throws InputError naming
  /// the file on a truncated or malformed graph and on one with no nodes.
  explicit ScanGraphSource(const std::string& path, const SourceOptions& options = {});

  size_t size() const override { return nodes_.size(); }
  /// Node i (file order); Scan::index = i. Throws InputError for a node with
  /// no points or a malformed point record.
  Scan read(size_t i) const override;
  bool hasLabels() const override { return false; }
  std::string describe() const override;

  /// Pose of node i as stored (also under Pose::Identity), and its id.
  const Eigen::Isometry3d& nodePose(size_t i) const { return nodes_.at(i).pose; }
  uint32_t nodeId(size_t i) const { return nodes_.at(i).id; }
  size_t edgeCount() const { return n_edges_; }

 private:
  struct Node {
    uint64_t points_offset = 0;  ///< byte offset of the first point record
    uint32_t n_points = 0;
    uint32_t id = 0;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  };
  std::string path_;
  bool identity_poses_ = false;
  std::vector<Node> nodes_;
  size_t n_edges_ = 0;
  uint64_t total_points_ = 0;
};

}  // namespace cndt::io
