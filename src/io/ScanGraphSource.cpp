#include "cndt_octomap/io/ScanGraphSource.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "FileAccess.h"
#include "ScanAssembly.h"
#include "cndt_octomap/Errors.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the .graph reader assumes a little-endian host");

namespace cndt::io {
namespace {

constexpr uint64_t kVectorBytes = 4 + 3 * 8;
constexpr uint64_t kQuaternionBytes = 4 + 4 * 8;
constexpr uint64_t kPoseBytes = kVectorBytes + kQuaternionBytes;
constexpr uint64_t kPointBytes = kVectorBytes;
constexpr uint64_t kMinNodeBytes = 4 + kPoseBytes + 4;  // a node without points
constexpr uint64_t kEdgeBytes = 4 + 4 + kPoseBytes + 8;

// Sequential reads that know how much of the file is left, so every count
// is checked against the bytes that could hold it before it is used.
class GraphCursor {
 public:
  GraphCursor(const std::string& path, uint64_t size)
      : path_(path), size_(size), in_(detail::openForReading(path)) {}

  uint64_t position() const { return pos_; }
  uint64_t remaining() const { return size_ - pos_; }

  void read(void* out, uint64_t n, const std::string& what) {
    if (n > remaining()) throw truncated(what);
    detail::readExactly(in_, out, static_cast<size_t>(n), path_, what);
    pos_ += n;
  }
  uint32_t u32(const std::string& what) {
    uint32_t v;
    read(&v, 4, what);
    return v;
  }
  void skip(uint64_t n, const std::string& what) {
    if (n > remaining()) throw truncated(what);
    pos_ += n;
    in_.seekg(static_cast<std::streamoff>(pos_));
    if (!in_) throw InputError(path_, "read error while skipping " + what);
  }
  Eigen::Isometry3d pose(const std::string& what) {
    unsigned char bytes[kPoseBytes];
    const uint64_t at = pos_;
    read(bytes, kPoseBytes, what);
    int32_t tag_t, tag_r;
    double t[3], q[4];
    std::memcpy(&tag_t, bytes, 4);
    std::memcpy(t, bytes + 4, sizeof(t));
    std::memcpy(&tag_r, bytes + kVectorBytes, 4);
    std::memcpy(q, bytes + kVectorBytes + 4, sizeof(q));
    if (tag_t != 3) throw marker(what + " translation", 3, tag_t, at);
    if (tag_r != 4) throw marker(what + " rotation", 4, tag_r, at + kVectorBytes);
    for (double v : t)
      if (!std::isfinite(v)) throw InputError(path_, what + " has a non-finite translation");
    const Eigen::Quaterniond rotation(q[0], q[1], q[2], q[3]);
    const double norm = rotation.norm();
    // OctoMap writes unit quaternions; allow rounding, refuse anything else.
    if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-3)
      throw InputError(path_, what + " rotation is not a unit quaternion (norm " + std::to_string(norm) + ")");
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = rotation.normalized().toRotationMatrix();
    T.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
    return T;
  }
  InputError truncated(const std::string& what) const {
    return InputError(path_, "truncated: the file ends inside " + what + " (at byte " + std::to_string(pos_) +
                                 " of " + std::to_string(size_) + ")");
  }
  InputError marker(const std::string& what, int expected, int32_t found, uint64_t at) const {
    return InputError(path_, "not an OctoMap ScanGraph: " + what + " should start with " +
                                 std::to_string(expected) + " at byte " + std::to_string(at) + ", found " +
                                 std::to_string(found));
  }

 private:
  std::string path_;
  uint64_t size_;
  std::ifstream in_;
  uint64_t pos_ = 0;
};

std::string nodeName(size_t i) { return "node " + std::to_string(i); }

}  // namespace

ScanGraphSource::ScanGraphSource(const std::string& path, const SourceOptions& options)
    : path_(path), identity_poses_(options.pose == SourceOptions::Pose::Identity) {
  GraphCursor cursor(path, detail::regularFileSize(path));
  const uint32_t n_nodes = cursor.u32("the node count");
  if (n_nodes == 0) throw InputError(path, "contains no scans (the graph has 0 nodes)");
  if (n_nodes > cursor.remaining() / kMinNodeBytes)
    throw InputError(path, "truncated or not a ScanGraph: " + std::to_string(n_nodes) + " nodes need at least " +
                               std::to_string(n_nodes * kMinNodeBytes) + " bytes, the file has " +
                               std::to_string(cursor.remaining()) + " after the count");
  nodes_.reserve(n_nodes);
  for (uint32_t i = 0; i < n_nodes; ++i) {
    Node node;
    node.n_points = cursor.u32(nodeName(i) + "'s point count");
    node.points_offset = cursor.position();
    if (node.n_points > (cursor.remaining() - std::min(cursor.remaining(), kPoseBytes + 4)) / kPointBytes)
      throw InputError(path, "truncated: " + nodeName(i) + " declares " + std::to_string(node.n_points) +
                                 " points but only " + std::to_string(cursor.remaining()) + " bytes remain");
    cursor.skip(node.n_points * kPointBytes, nodeName(i) + "'s points");
    node.pose = cursor.pose(nodeName(i) + "'s pose");
    node.id = cursor.u32(nodeName(i) + "'s id");
    total_points_ += node.n_points;
    nodes_.push_back(node);
  }
  const uint32_t n_edges = cursor.u32("the edge count");
  if (n_edges > cursor.remaining() / kEdgeBytes)
    throw InputError(path, "truncated: " + std::to_string(n_edges) + " edges need " +
                               std::to_string(uint64_t{n_edges} * kEdgeBytes) + " bytes, " +
                               std::to_string(cursor.remaining()) + " remain");
  for (uint32_t e = 0; e < n_edges; ++e) {
    const std::string name = "edge " + std::to_string(e);
    cursor.skip(8, name + "'s node ids");
    cursor.pose(name + "'s constraint");
    cursor.skip(8, name + "'s weight");
  }
  n_edges_ = n_edges;
  if (cursor.remaining() != 0)
    throw InputError(path, std::to_string(cursor.remaining()) +
                               " unexpected bytes after the last edge: not an OctoMap ScanGraph");
}

Scan ScanGraphSource::read(size_t i) const {
  if (i >= nodes_.size())
    throw std::out_of_range("ScanGraphSource::read: index " + std::to_string(i) + " of " +
                            std::to_string(nodes_.size()) + " nodes");
  const Node& node = nodes_[i];
  if (node.n_points == 0) throw InputError(path_, nodeName(i) + " contains no points");
  Scan scan = detail::beginScan(path_, i, identity_poses_ ? Eigen::Isometry3d::Identity() : node.pose,
                                node.n_points, false);
  auto in = detail::openForReading(path_);
  in.seekg(static_cast<std::streamoff>(node.points_offset));
  // In blocks, so that reading a node costs its points, not twice their size.
  constexpr size_t kBlock = 4096;
  std::vector<unsigned char> block(kBlock * kPointBytes);
  for (size_t done = 0; done < node.n_points;) {
    const size_t n = std::min<size_t>(kBlock, node.n_points - done);
    detail::readExactly(in, block.data(), n * kPointBytes, path_, nodeName(i) + "'s points");
    for (size_t k = 0; k < n; ++k) {
      const unsigned char* record = block.data() + k * kPointBytes;
      int32_t tag;
      double p[3];
      std::memcpy(&tag, record, 4);
      std::memcpy(p, record + 4, sizeof(p));
      if (tag != 3)
        throw InputError(path_, "not an OctoMap ScanGraph: point " + std::to_string(done + k) + " of " +
                                    nodeName(i) + " should start with 3, found " + std::to_string(tag));
      detail::addSensorPoint(scan, p[0], p[1], p[2]);
    }
    done += n;
  }
  return scan;
}

std::string ScanGraphSource::describe() const {
  return "OctoMap ScanGraph " + path_ + " (" + std::to_string(nodes_.size()) +
         (nodes_.size() == 1 ? " scan, " : " scans, ") +
         std::to_string(total_points_) + " points, " + std::to_string(n_edges_) + " edges; " +
         (identity_poses_ ? "identity poses" : "node poses") + ")";
}

}  // namespace cndt::io
