#pragma once
// A C-NDT-OM map cell: OctoMap's log-odds occupancy plus, for cells that
// hold evidence, an NdtCell payload (Gaussian, labels, cluster, membership,
// recent hit/pass counts). The payload lives behind a 32-bit handle stored in
// OcTreeNode's tail padding, so a node is 16 bytes like octomap::OcTreeNode:
// free cells and inner nodes -- most of a map -- cost exactly what they cost
// in OcTree.

#include <octomap/OcTreeNode.h>

#include <Eigen/Core>
#include <cstdint>
#include <iosfwd>

#include "cndt_octomap/NdtCell.h"
#include "cndt_octomap/detail/NdtCellPool.h"

namespace cndt {

class ClusteredNdtOcTree;
class NdtUpdate;

class ClusteredNdtOcTreeNode : public octomap::OcTreeNode {
  friend class ClusteredNdtOcTree;  // frees emptied child arrays (see deleteNode)
  friend class NdtUpdate;           // creates and prunes children during a parallel update

 public:
  ClusteredNdtOcTreeNode() = default;
  /// Deep copy of the node, its payload and all its children, each child as
  /// a ClusteredNdtOcTreeNode (OcTreeDataNode's own copy constructor would
  /// slice them into plain OcTreeDataNode<float>).
  ClusteredNdtOcTreeNode(const ClusteredNdtOcTreeNode& rhs);
  ClusteredNdtOcTreeNode& operator=(const ClusteredNdtOcTreeNode&) = delete;
  ~ClusteredNdtOcTreeNode() { detail::NdtCellPool::release(cell_); }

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
  bool hasPayload() const { return cell_ != 0; }
  const NdtCell* payload() const { return cell_ ? &detail::NdtCellPool::at(cell_) : nullptr; }
  NdtCell* payload() { return cell_ ? &detail::NdtCellPool::at(cell_) : nullptr; }
  NdtCell& ensurePayload();
  void clearPayload() {
    detail::NdtCellPool::release(cell_);
    cell_ = 0;
  }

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
  bool hasGaussian() const { return cell_ && payload()->gaussian_valid; }
  Eigen::Vector3d getMean() const;
  /// Sample covariance of the cell's points (unregularised).
  Eigen::Matrix3d getCovariance() const;
  /// Cluster id (0: in no cluster). Ids are canonical after every scan.
  uint32_t getClusterId() const { return cell_ ? payload()->cluster : 0u; }
  /// Membership delta in [0, 1] (0 outside clusters).
  float getMembership() const { return cell_ ? payload()->membership : 0.0f; }
  /// o: recent scans that hit the cell (decayed count).
  float getHitCount() const { return cell_ ? payload()->hits : 0.0f; }
  /// e: recent scans whose rays passed through its Gaussian without a hit.
  float getPassCount() const { return cell_ ? payload()->passes : 0.0f; }

 private:
  uint32_t cell_ = 0;  // NdtCellPool handle; 0: no payload
};

static_assert(sizeof(ClusteredNdtOcTreeNode) == sizeof(octomap::OcTreeNode),
              "the payload handle must fit OcTreeNode's tail padding");

}  // namespace cndt
