#include "cndt_octomap/view/CellTable.h"

#include "TreeWalk.h"

namespace cndt::view {
namespace {

void appendKey(std::vector<uint16_t>& keys, const detail::Key0& k) { keys.insert(keys.end(), k.begin(), k.end()); }

}  // namespace

CellTable occupiedCells(const ClusteredNdtOcTree& tree) {
  CellTable t;
  auto add = [&](const ClusteredNdtOcTreeNode& leaf, const detail::Key0& key0, unsigned depth) {
    if (!tree.isNodeOccupied(leaf)) return;
    appendKey(t.key, key0);
    t.depth.push_back(static_cast<uint8_t>(depth));
    t.log_odds.push_back(leaf.getLogOdds());
    const NdtCell* cell = leaf.payload();
    t.flags.push_back(static_cast<uint8_t>((cell ? kCellHasPayload : 0) | (leaf.hasGaussian() ? kCellHasGaussian : 0)));
    t.label.push_back(leaf.getLabel());
    t.instance.push_back(leaf.getInstance());
    t.cluster.push_back(leaf.getClusterId());
    t.membership.push_back(leaf.getMembership());
    t.points.push_back(leaf.getPointCount());
    t.hits.push_back(leaf.getHitCount());
    t.passes.push_back(leaf.getPassCount());
    if (cell) {
      t.mean.insert(t.mean.end(), cell->moments.mean.begin(), cell->moments.mean.end());
      const std::array<float, 6> cov = packSymmetric(cell->moments.covariance());
      t.covariance.insert(t.covariance.end(), cov.begin(), cov.end());
      const int n = cell->labels.size();
      t.hist_count.push_back(static_cast<uint8_t>(n));
      for (int i = 0; i < n; ++i) {
        t.hist_label.push_back(cell->labels.entry(i).label);
        t.hist_weight.push_back(cell->labels.entry(i).weight);
      }
    } else {
      t.mean.insert(t.mean.end(), 3, 0.0f);
      t.covariance.insert(t.covariance.end(), 6, 0.0f);
      t.hist_count.push_back(0);
    }
  };
  detail::walkLeaves(tree, add);
  return t;
}

FreeCellTable freeCells(const ClusteredNdtOcTree& tree) {
  FreeCellTable t;
  auto add = [&](const ClusteredNdtOcTreeNode& leaf, const detail::Key0& key0, unsigned depth) {
    if (tree.isNodeOccupied(leaf)) return;
    appendKey(t.key, key0);
    t.depth.push_back(static_cast<uint8_t>(depth));
    t.log_odds.push_back(leaf.getLogOdds());
  };
  detail::walkLeaves(tree, add);
  return t;
}

}  // namespace cndt::view
