// OctoMap's own map files read into a ClusteredNdtOcTree: .bt files (read
// as OcTree reads them) and octomap::OcTree's .ot. Both hold occupancy only,
// so their cells get no payload; a map read from them continues in any mode.
//
// The node readers are OctoMap's formats re-read with checks: OctoMap's own
// recurse as deep as the data says, so a corrupt file can send them below
// the finest level or off the end of the stream; these stop at depth 16
// and at the end of the data with a cndt::MapFormatError.

#include <cmath>
#include <fstream>
#include <istream>
#include <stdexcept>
#include <string>

#include "OctoMapHeader.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/Errors.h"

namespace cndt {

// ---- .bt --------------------------------------------------------------------------

std::istream& ClusteredNdtOcTree::readBinaryData(std::istream& s) {
  if (this->root)
    throw std::logic_error("readBinaryData reads into an empty tree only (clear() it first)");
  this->root = new ClusteredNdtOcTreeNode();
  size_t nodes = 1;
  try {
    readBinaryNodeChecked(s, this->root, 0, nodes);
  } catch (const MapFormatError&) {
    clear();
    throw;
  }
  this->tree_size = nodes;
  this->size_changed = true;
  return s;
}

void ClusteredNdtOcTree::readBinaryNodeChecked(std::istream& s, ClusteredNdtOcTreeNode* node,
                                               unsigned depth, size_t& nodes) {
  unsigned char bits[2];
  s.read(reinterpret_cast<char*>(bits), 2);
  if (s.gcount() != 2) throw MapFormatError("truncated .bt data");
  // Two bits per child, children 0-3 in the first byte: 01 free leaf,
  // 10 occupied leaf, 11 inner node, 00 none. Values as OcTree's reader
  // sets them: leaves at the clamping thresholds, inner nodes the maximum
  // of their children, the root the occupied threshold.
  node->setLogOdds(this->clamping_thres_max);
  unsigned char codes[8];
  for (unsigned i = 0; i < 8; ++i) {
    codes[i] = static_cast<unsigned char>((bits[i / 4] >> ((i % 4) * 2)) & 3u);
    if (codes[i] == 0) continue;
    if (depth >= this->tree_depth) throw MapFormatError("corrupt .bt data: children below the finest level");
    ClusteredNdtOcTreeNode* child = Base::createNodeChild(node, i);
    ++nodes;
    child->setLogOdds(codes[i] == 1 ? this->clamping_thres_min : this->clamping_thres_max);
  }
  for (unsigned i = 0; i < 8; ++i) {
    if (codes[i] != 3) continue;
    ClusteredNdtOcTreeNode* child = Base::getNodeChild(node, i);
    readBinaryNodeChecked(s, child, depth + 1, nodes);
    child->setLogOdds(child->getMaxChildLogOdds());
  }
}

void ClusteredNdtOcTree::readBinaryBody(std::istream& s, const detail::OctoMapHeader& h) {
  // OcTree reads only .bt files that name it; a .bt written through
  // AbstractOccupancyOcTree::writeBinary names this tree.
  if (h.id != "OcTree" && h.id != getTreeType())
    throw MapFormatError("the .bt file holds an octomap::" + h.id +
                         " (this tree reads the .bt files of octomap::OcTree, as OcTree does)");
  ClusteredNdtOcTree fresh(h.res);  // this map stays as it is if the data is bad
  fresh.clamping_thres_min = this->clamping_thres_min;
  fresh.clamping_thres_max = this->clamping_thres_max;
  if (h.size > 0) fresh.readBinaryData(s);
  if (fresh.size() != h.size)
    throw MapFormatError("corrupt .bt data: the header says " + std::to_string(h.size) +
                         " nodes, the data holds " + std::to_string(fresh.size()));
  adoptNodes(fresh, h.res);
}

bool ClusteredNdtOcTree::readBinary(std::istream& s) {
  const detail::OctoMapHeader h = detail::readOctoMapHeader(s);
  if (!h.binary)
    throw MapFormatError("an .ot stream, not a .bt (read it with the file constructor or AbstractOcTree::read)");
  readBinaryBody(s, h);
  return true;
}

bool ClusteredNdtOcTree::readBinary(const std::string& filename) {
  std::ifstream in(filename, std::ios::binary);
  if (!in.is_open()) throw FileError(filename, "cannot open the .bt file");
  try {
    return readBinary(in);
  } catch (const MapFormatError& e) {
    throw MapFormatError(filename + ": " + e.what());
  }
}

// ---- octomap::OcTree's .ot ------------------------------------------------------------

void ClusteredNdtOcTree::readOcTreeNode(std::istream& s, ClusteredNdtOcTreeNode* node, unsigned depth,
                                        size_t& nodes) {
  // OcTreeNode::writeData: the float log-odds, then a bit mask of children.
  float log_odds = 0.0f;
  s.read(reinterpret_cast<char*>(&log_odds), sizeof(log_odds));
  char children = 0;
  s.read(&children, 1);
  if (!s) throw MapFormatError("truncated octomap::OcTree data");
  if (!std::isfinite(log_odds)) throw MapFormatError("corrupt octomap::OcTree data: a log-odds value is not finite");
  node->setLogOdds(log_odds);
  const auto mask = static_cast<unsigned char>(children);
  if (mask != 0 && depth >= this->tree_depth)
    throw MapFormatError("corrupt octomap::OcTree data: children below the finest level");
  for (unsigned i = 0; i < 8; ++i) {
    if (!(mask & (1u << i))) continue;
    ++nodes;
    readOcTreeNode(s, Base::createNodeChild(node, i), depth + 1, nodes);
  }
}

void ClusteredNdtOcTree::readOcTreeBody(std::istream& s, const detail::OctoMapHeader& h) {
  ClusteredNdtOcTree fresh(h.res);
  if (h.size > 0) {  // as AbstractOcTree::read, which reads no data for an empty tree
    fresh.root = new ClusteredNdtOcTreeNode();
    size_t nodes = 1;
    fresh.readOcTreeNode(s, fresh.root, 0, nodes);
    fresh.tree_size = nodes;
  }
  if (fresh.size() != h.size)
    throw MapFormatError("corrupt octomap::OcTree data: the header says " + std::to_string(h.size) +
                         " nodes, the data holds " + std::to_string(fresh.size()));
  adoptNodes(fresh, h.res);
}

void ClusteredNdtOcTree::adoptNodes(ClusteredNdtOcTree& fresh, double resolution) {
  clear();
  this->setResolution(resolution);
  this->swapContent(fresh);
  this->size_changed = true;
  scan_count_ = 0;  // an OctoMap file does not say how many scans made it
}

}  // namespace cndt
