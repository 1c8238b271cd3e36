#include "cndt_octomap/io/ColorOcTreeExport.h"

#include <ostream>

#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/Errors.h"

namespace cndt::io {
namespace {

// ColorOcTree keeps its root protected and offers no call that creates a
// node above the finest depth; copying a tree with pruned leaves needs both.
class ColorOcTreeBuilder : public octomap::ColorOcTree {
 public:
  using octomap::ColorOcTree::ColorOcTree;

  octomap::ColorOcTreeNode* makeRoot() {
    if (!this->root) {
      this->root = new octomap::ColorOcTreeNode();
      ++this->tree_size;
      this->size_changed = true;
    }
    return this->root;
  }
};

struct Copier {
  const ClusteredNdtOcTree& source;
  ColorOcTreeBuilder& target;
  const ColorOcTreeExportOptions& options;

  bool exported(const ClusteredNdtOcTreeNode& leaf) const {
    return options.include_free || source.isNodeOccupied(leaf);
  }

  // Whether the subtree below `node` holds an exported leaf (so that the
  // copy has no empty branches).
  bool hasExportedLeaf(const ClusteredNdtOcTreeNode* node) const {
    if (!source.nodeHasChildren(node)) return exported(*node);
    for (unsigned i = 0; i < 8; ++i)
      if (source.nodeChildExists(node, i) && hasExportedLeaf(source.getNodeChild(node, i))) return true;
    return false;
  }

  void copy(const ClusteredNdtOcTreeNode* from, octomap::ColorOcTreeNode* to) {
    to->setLogOdds(from->getLogOdds());
    if (!source.nodeHasChildren(from)) {
      const Rgb c = cellColor(*from, options.coloring);
      to->setColor(c.r, c.g, c.b);
      return;
    }
    for (unsigned i = 0; i < 8; ++i) {
      if (!source.nodeChildExists(from, i)) continue;
      const ClusteredNdtOcTreeNode* child = source.getNodeChild(from, i);
      if (!hasExportedLeaf(child)) continue;
      copy(child, target.createNodeChild(to, i));
    }
  }
};

}  // namespace

Rgb cellColor(const ClusteredNdtOcTreeNode& leaf, CellColoring coloring) {
  switch (coloring) {
    case CellColoring::Label: return labelColor(leaf.getLabel());
    case CellColoring::Cluster: return clusterColor(leaf.getClusterId());
    case CellColoring::Membership:
      return leaf.getClusterId() == 0 ? kUnclusteredColor : rampColor(leaf.getMembership());
    case CellColoring::Occupancy: return rampColor(leaf.getOccupancy());
  }
  return kUnclusteredColor;
}

std::unique_ptr<octomap::ColorOcTree> toColorOcTree(const ClusteredNdtOcTree& tree,
                                                    const ColorOcTreeExportOptions& options) {
  auto out = std::make_unique<ColorOcTreeBuilder>(tree.getResolution());
  out->setOccupancyThres(tree.getOccupancyThres());
  out->setClampingThresMin(tree.getClampingThresMin());
  out->setClampingThresMax(tree.getClampingThresMax());
  out->setProbHit(tree.getProbHit());
  out->setProbMiss(tree.getProbMiss());
  const ClusteredNdtOcTreeNode* root = tree.getRoot();
  Copier copier{tree, *out, options};
  if (root && copier.hasExportedLeaf(root)) {
    copier.copy(root, out->makeRoot());
    out->updateInnerOccupancy();  // inner occupancy = max of children, colour = their average
  }
  return out;
}

void writeColorOcTree(const ClusteredNdtOcTree& tree, const std::string& path,
                      const ColorOcTreeExportOptions& options) {
  writeColorOcTree(*toColorOcTree(tree, options), path);
}

void writeColorOcTree(const octomap::ColorOcTree& colored, const std::string& path) {
  writeFileAtomically(path, [&](std::ostream& os) {
    if (!colored.write(os) || !os) throw FileError(path, "writing the ColorOcTree failed");
  });
}

}  // namespace cndt::io
