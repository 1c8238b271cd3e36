#pragma once
// A C-NDT-OM map cell: OctoMap's log-odds occupancy plus, for cells that
// hold evidence, an NdtCell payload (Gaussian, labels, cluster, membership,
// recent hit/pass counts). The payload lives behind one pointer so that free
// cells and inner nodes -- most of a map -- cost 8 bytes more than an
// octomap::OcTreeNode and nothing else.

#include <octomap/OcTreeNode.h>

#include <Eigen/Core>
#include <cstdint>
#include <iosfwd>
#include <memory>

#include "cndt_octomap/NdtCell.h"

namespace cndt {

class ClusteredNdtOcTree;

class ClusteredNdtOcTreeNode : public octomap::OcTreeNode {
  friend class ClusteredNdtOcTree;  // frees emptied child arrays (see deleteNode)

 public:
  ClusteredNdtOcTreeNode() = default;
  /// Deep copy of the node, its payload and all its children, each child as
  /// a ClusteredNdtOcTreeNode (OcTreeDataNode's own copy constructor would
  /// slice them into plain OcTreeDataNode<float>).
  ClusteredNdtOcTreeNode(const ClusteredNdtOcTreeNode& rhs);
  ClusteredNdtOcTreeNode& operator=(const ClusteredNdtOcTreeNode&) = delete;
  ~ClusteredNdtOcTreeNode() = default;

  /// Equal log-odds and equal payload (both absent, or equal contents).
  bool operator==(const ClusteredNdtOcTreeNode& rhs) const;

  /// Copies log-odds and payload, not the children (OctoMap's expand/prune
  /// contract; pruning only ever collapses payload-free nodes).
  void copyData(const ClusteredNdtOcTreeNode& from);

  /// Node serialisation of the native .ot format: log-odds, a payload flag,
  /// and the payload fields. readData leaves the stream failed on bad data;
  /// the tree's reader validates and reports.
  std::istream& readData(std::istream& s);
  std::ostream& writeData(std::ostream& s) const;

  // ---- payload ----------------------------------------------------------
  bool hasPayload() const { return cell_ != nullptr; }
  const NdtCell* payload() const { return cell_.get(); }
  NdtCell* payload() { return cell_.get(); }
  NdtCell& ensurePayload();
  void clearPayload() { cell_.reset(); }

  // ---- accessors (all safe on payload-free cells) ------------------------
  /// Majority semantic class (low 16 bits of the SemanticKITTI label); 0 if none.
  uint16_t getLabel() const;
  /// Instance id of the majority class's heaviest instance; 0 if none.
  uint16_t getInstance() const;
  /// Accumulated weight (points) of `class_id` in this cell.
  float getLabelCount(uint16_t class_id) const;
  /// N: points merged into the Gaussian (capped).
  float getPointCount() const;
  /// Whether the Gaussian has enough points to be used by the ray model.
  bool hasGaussian() const { return cell_ && cell_->gaussian_valid; }
  Eigen::Vector3d getMean() const;
  /// Sample covariance of the cell's points (unregularised).
  Eigen::Matrix3d getCovariance() const;
  /// Cluster id (0: in no cluster). Ids are canonical after every scan.
  uint32_t getClusterId() const { return cell_ ? cell_->cluster : 0u; }
  /// Membership delta in [0, 1] (0 outside clusters).
  float getMembership() const { return cell_ ? cell_->membership : 0.0f; }
  /// o: recent scans that hit the cell (decayed count).
  float getHitCount() const { return cell_ ? cell_->hits : 0.0f; }
  /// e: recent scans whose rays passed through its Gaussian without a hit.
  float getPassCount() const { return cell_ ? cell_->passes : 0.0f; }

  /// Heap bytes of the payload (0 when there is none).
  static constexpr size_t payloadBytes() { return sizeof(NdtCell); }

 private:
  std::unique_ptr<NdtCell> cell_;
};

}  // namespace cndt
