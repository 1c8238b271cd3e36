#include "cndt_octomap/view/LevelOfDetail.h"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>
#include <utility>

#include "TreeWalk.h"

namespace cndt::view {
namespace {

constexpr unsigned kTreeDepth = 16;

// Counts by id, kept sorted by id; maps hold few distinct ids per node.
template <typename Id>
using Tally = std::vector<std::pair<Id, uint64_t>>;

template <typename Id>
void addTo(Tally<Id>& tally, Id id, uint64_t n) {
  auto it = std::lower_bound(tally.begin(), tally.end(), id,
                             [](const std::pair<Id, uint64_t>& e, Id v) { return e.first < v; });
  if (it != tally.end() && it->first == id)
    it->second += n;
  else
    tally.insert(it, {id, n});
}

// The id with the largest count; ties go to the lower id (the first in order).
template <typename Id>
Id mostCommon(const Tally<Id>& tally) {
  Id best{};
  uint64_t best_n = 0;
  for (const auto& [id, n] : tally)
    if (n > best_n) best = id, best_n = n;
  return best;
}

// What the occupied cells below a node have.
struct Summary {
  uint64_t cells = 0;  // occupied finest cells
  Tally<uint16_t> labels;
  Tally<uint32_t> clusters;  // id 0 counts the unclustered cells
  double membership_sum = 0.0;
  uint64_t clustered = 0;
  uint64_t changed = 0;

  void merge(const Summary& o) {
    cells += o.cells;
    for (const auto& [id, n] : o.labels) addTo(labels, id, n);
    for (const auto& [id, n] : o.clusters) addTo(clusters, id, n);
    membership_sum += o.membership_sum;
    clustered += o.clustered;
    changed += o.changed;
  }
};

class LodBuilder {
 public:
  LodBuilder(const ClusteredNdtOcTree& tree, std::vector<LodLevel>& levels, const std::vector<CellChange>* changes)
      : tree_(tree), levels_(levels), changes_(changes) {
    for (LodLevel& level : levels_) level_at_[level.depth] = &level;
  }

  Summary visit(const ClusteredNdtOcTreeNode* node, const detail::Key0& key0, unsigned depth) {
    Summary s;
    if (!tree_.nodeHasChildren(node)) {
      if (!tree_.isNodeOccupied(node)) return s;
      s.cells = uint64_t{1} << (3 * (kTreeDepth - depth));
      s.labels.push_back({node->getLabel(), s.cells});
      s.clusters.push_back({node->getClusterId(), s.cells});
      if (node->getClusterId() != 0) {
        s.membership_sum = static_cast<double>(node->getMembership()) * static_cast<double>(s.cells);
        s.clustered = s.cells;
      }
      if (changes_) {
        if (next_leaf_ >= changes_->size())
          throw std::invalid_argument("levelsOfDetail: fewer changes than occupied leaves");
        if ((*changes_)[next_leaf_] != CellChange::Kept) s.changed = s.cells;
      }
      ++next_leaf_;
      // A leaf coarser than a level stands for itself there.
      for (unsigned d = depth; d < kTreeDepth; ++d)
        if (level_at_[d]) emit(*level_at_[d], *node, key0, depth, s);
      return s;
    }
    for (unsigned i = 0; i < 8; ++i)
      if (tree_.nodeChildExists(node, i))
        s.merge(visit(tree_.getNodeChild(node, i), detail::childKey0(key0, depth, i), depth + 1));
    if (s.cells > 0 && level_at_[depth]) emit(*level_at_[depth], *node, key0, depth, s);
    return s;
  }

  size_t leavesSeen() const { return next_leaf_; }

 private:
  static void emit(LodLevel& level, const ClusteredNdtOcTreeNode& node, const detail::Key0& key0, unsigned depth,
                   const Summary& s) {
    level.key.insert(level.key.end(), key0.begin(), key0.end());
    level.box_depth.push_back(static_cast<uint8_t>(depth));
    level.log_odds.push_back(node.getLogOdds());
    level.cells.push_back(static_cast<uint32_t>(std::min<uint64_t>(s.cells, std::numeric_limits<uint32_t>::max())));
    level.label.push_back(mostCommon(s.labels));
    level.cluster.push_back(mostCommon(s.clusters));
    level.membership.push_back(s.clustered ? static_cast<float>(s.membership_sum / static_cast<double>(s.clustered))
                                           : 0.0f);
    level.changed.push_back(static_cast<uint32_t>(std::min<uint64_t>(s.changed, std::numeric_limits<uint32_t>::max())));
  }

  const ClusteredNdtOcTree& tree_;
  std::vector<LodLevel>& levels_;
  const std::vector<CellChange>* changes_;
  std::array<LodLevel*, kTreeDepth + 1> level_at_{};
  size_t next_leaf_ = 0;
};

// Boxes per level: count[d] = nodes of depth d with an occupied leaf below,
// plus occupied leaves shallower than d; count[16] = occupied leaves.
// Returns whether the subtree holds an occupied leaf.
bool countBoxes(const ClusteredNdtOcTree& tree, const ClusteredNdtOcTreeNode* node, unsigned depth,
                std::array<size_t, kTreeDepth + 1>& count) {
  if (!tree.nodeHasChildren(node)) {
    if (!tree.isNodeOccupied(node)) return false;
    for (unsigned d = depth; d <= kTreeDepth; ++d) ++count[d];
    return true;
  }
  bool any = false;
  for (unsigned i = 0; i < 8; ++i)
    if (tree.nodeChildExists(node, i)) any |= countBoxes(tree, tree.getNodeChild(node, i), depth + 1, count);
  if (any) ++count[depth];
  return any;
}

}  // namespace

std::vector<LodLevel> levelsOfDetail(const ClusteredNdtOcTree& tree, const LodOptions& options,
                                     const std::vector<CellChange>* changes) {
  std::vector<LodLevel> levels;
  const ClusteredNdtOcTreeNode* root = tree.getRoot();
  if (!root) return levels;
  std::array<size_t, kTreeDepth + 1> count{};
  countBoxes(tree, root, 0, count);
  for (unsigned d = kTreeDepth - 1; d >= std::max(options.min_depth, 1u) && count[d + 1] > options.max_boxes; --d) {
    levels.emplace_back();
    levels.back().depth = d;
  }
  if (levels.empty()) return levels;
  LodBuilder builder(tree, levels, changes);
  builder.visit(root, detail::Key0{0, 0, 0}, 0);
  if (changes && builder.leavesSeen() != changes->size())
    throw std::invalid_argument("levelsOfDetail: the changes do not match the occupied leaves of the map");
  if (!changes)
    for (LodLevel& level : levels) level.changed.clear();
  return levels;
}

}  // namespace cndt::view
