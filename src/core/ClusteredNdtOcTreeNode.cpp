#include "cndt_octomap/ClusteredNdtOcTreeNode.h"

#include <cmath>
#include <istream>
#include <ostream>

#include "CellSerialization.h"

namespace cndt {

ClusteredNdtOcTreeNode::ClusteredNdtOcTreeNode(const ClusteredNdtOcTreeNode& rhs)
    : octomap::OcTreeNode() {
  value = rhs.value;
  if (rhs.cell_) ensurePayload() = *rhs.payload();
  if (rhs.children != nullptr) {
    allocChildren();
    for (unsigned i = 0; i < 8; ++i) {
      if (rhs.children[i] != nullptr)
        children[i] =
            new ClusteredNdtOcTreeNode(*static_cast<const ClusteredNdtOcTreeNode*>(rhs.children[i]));
    }
  }
}

bool ClusteredNdtOcTreeNode::operator==(const ClusteredNdtOcTreeNode& rhs) const {
  if (value != rhs.value) return false;
  if (!cell_ || !rhs.cell_) return !cell_ && !rhs.cell_;
  return *payload() == *rhs.payload();
}

void ClusteredNdtOcTreeNode::copyData(const ClusteredNdtOcTreeNode& from) {
  value = from.value;
  if (from.cell_)
    ensurePayload() = *from.payload();
  else
    clearPayload();
}

NdtCell& ClusteredNdtOcTreeNode::ensurePayload() {
  if (!cell_) cell_ = detail::NdtCellPool::allocate();
  return *payload();
}

uint16_t ClusteredNdtOcTreeNode::getLabel() const {
  return cell_ ? payload()->labels.majorityClass() : uint16_t{0};
}

uint16_t ClusteredNdtOcTreeNode::getInstance() const {
  return cell_ ? payload()->labels.majorityInstance() : uint16_t{0};
}

float ClusteredNdtOcTreeNode::getLabelCount(uint16_t class_id) const {
  return cell_ ? payload()->labels.classWeight(class_id) : 0.0f;
}

float ClusteredNdtOcTreeNode::getPointCount() const { return cell_ ? payload()->moments.count : 0.0f; }

Eigen::Vector3d ClusteredNdtOcTreeNode::getMean() const {
  return cell_ ? payload()->moments.meanVector() : Eigen::Vector3d::Zero();
}

Eigen::Matrix3d ClusteredNdtOcTreeNode::getCovariance() const {
  return cell_ ? payload()->moments.covariance() : Eigen::Matrix3d::Zero();
}

std::ostream& ClusteredNdtOcTreeNode::writeData(std::ostream& s) const {
  detail::BinaryWriter w(s);
  detail::writeNodeData(w, *this);
  return s;
}

std::istream& ClusteredNdtOcTreeNode::readData(std::istream& s) {
  detail::BinaryReader r(s);
  try {
    detail::readNodeData(r, *this);
  } catch (const MapFormatError&) {
    s.setstate(std::ios::failbit);
  }
  return s;
}

}  // namespace cndt
