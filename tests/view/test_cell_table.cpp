// The view module's tables of a map: every leaf once, in Morton order, with
// the payload exactly as the nodes hold it; the levels of detail; the diff.

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "ViewTestScene.h"
#include "cndt_octomap/view/CellTable.h"
#include "cndt_octomap/view/LevelOfDetail.h"
#include "cndt_octomap/view/MapDiff.h"

namespace cndt::view {
namespace {

using test::viewMaps;

// Morton code with z most significant, as the tables order leaves.
uint64_t morton(const uint16_t* k) {
  uint64_t m = 0;
  for (int bit = 15; bit >= 0; --bit)
    for (int axis = 2; axis >= 0; --axis) m = m << 1 | ((k[axis] >> bit) & 1u);
  return m;
}

TEST(ViewCellTable, HoldsEveryOccupiedLeafOnceWithItsPayload) {
  const ClusteredNdtOcTree& tree = viewMaps().before;
  const CellTable t = occupiedCells(tree);
  std::map<std::tuple<int, int, int>, size_t> index;
  for (size_t i = 0; i < t.size(); ++i) {
    ASSERT_EQ(t.depth[i], 16) << "C-NDT-OM never prunes occupied cells";
    index[{t.key[3 * i], t.key[3 * i + 1], t.key[3 * i + 2]}] = i;
  }
  ASSERT_EQ(index.size(), t.size()) << "a leaf listed twice";
  size_t occupied = 0, with_labels = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    ++occupied;
    const auto found = index.find({it.getKey()[0], it.getKey()[1], it.getKey()[2]});
    ASSERT_NE(found, index.end()) << "an occupied leaf is missing";
    const size_t i = found->second;
    for (int a = 0; a < 3; ++a)
      EXPECT_DOUBLE_EQ(leafCentre(t.key[3 * i + a], t.depth[i], tree.getResolution()),
                       tree.keyToCoord(it.getKey()[a], it.getDepth()));
    const ClusteredNdtOcTreeNode& n = *it;
    EXPECT_EQ(t.log_odds[i], n.getLogOdds());
    EXPECT_EQ(t.label[i], n.getLabel());
    EXPECT_EQ(t.instance[i], n.getInstance());
    EXPECT_EQ(t.cluster[i], n.getClusterId());
    EXPECT_EQ(t.membership[i], n.getMembership());
    EXPECT_EQ(t.points[i], n.getPointCount());
    EXPECT_EQ(t.hits[i], n.getHitCount());
    EXPECT_EQ(t.passes[i], n.getPassCount());
    EXPECT_EQ((t.flags[i] & kCellHasPayload) != 0, n.hasPayload());
    EXPECT_EQ((t.flags[i] & kCellHasGaussian) != 0, n.hasGaussian());
    if (n.hasPayload()) {
      for (int a = 0; a < 3; ++a) EXPECT_FLOAT_EQ(t.mean[3 * i + a], static_cast<float>(n.getMean()(a)));
      const Eigen::Matrix3d cov = n.getCovariance();
      EXPECT_FLOAT_EQ(t.covariance[6 * i + 1], static_cast<float>(cov(0, 1)));
      EXPECT_FLOAT_EQ(t.covariance[6 * i + 5], static_cast<float>(cov(2, 2)));
      with_labels += t.hist_count[i] > 0;
    }
  }
  EXPECT_EQ(occupied, t.size());
  EXPECT_GT(with_labels, t.size() / 2);
  // The histogram entries line up with the cells.
  size_t entries = 0;
  for (uint8_t n : t.hist_count) entries += n;
  EXPECT_EQ(entries, t.hist_label.size());
  EXPECT_EQ(entries, t.hist_weight.size());
}

TEST(ViewCellTable, ListsLeavesInMortonOrder) {
  const CellTable t = occupiedCells(viewMaps().before);
  ASSERT_GT(t.size(), 100u);
  for (size_t i = 1; i < t.size(); ++i)
    ASSERT_LT(morton(&t.key[3 * (i - 1)]), morton(&t.key[3 * i])) << "at " << i;
  const FreeCellTable f = freeCells(viewMaps().before);
  size_t free_leaves = 0;
  for (auto it = viewMaps().before.begin_leafs(), end = viewMaps().before.end_leafs(); it != end; ++it)
    free_leaves += !viewMaps().before.isNodeOccupied(*it);
  EXPECT_EQ(f.size(), free_leaves);
  EXPECT_LT(*std::min_element(f.depth.begin(), f.depth.end()), 16) << "free space is pruned into coarser leaves";
}

TEST(ViewLevelOfDetail, EachLevelCoversEveryOccupiedCellOnceWithItsMajority) {
  const ClusteredNdtOcTree& tree = viewMaps().before;
  const CellTable t = occupiedCells(tree);
  LodOptions options;
  options.max_boxes = 64;
  const std::vector<LodLevel> levels = levelsOfDetail(tree, options);
  ASSERT_GE(levels.size(), 2u);
  for (size_t l = 0; l < levels.size(); ++l) {
    const LodLevel& level = levels[l];
    EXPECT_EQ(level.depth, 15u - l) << "levels go from fine to coarse, one depth at a time";
    const unsigned shift = 16 - level.depth;
    // Brute force: group the leaves by their ancestor at this depth.
    std::map<std::tuple<int, int, int>, std::map<uint16_t, int>> groups;
    for (size_t i = 0; i < t.size(); ++i)
      ++groups[{t.key[3 * i] >> shift, t.key[3 * i + 1] >> shift, t.key[3 * i + 2] >> shift}][t.label[i]];
    ASSERT_EQ(level.size(), groups.size()) << "depth " << level.depth;
    uint64_t cells = 0;
    for (size_t b = 0; b < level.size(); ++b) {
      const std::tuple<int, int, int> node{level.key[3 * b] >> shift, level.key[3 * b + 1] >> shift,
                                           level.key[3 * b + 2] >> shift};
      for (int a = 0; a < 3; ++a) EXPECT_EQ(level.key[3 * b + a] % (1u << shift), 0u) << "key not the node's corner";
      ASSERT_TRUE(groups.count(node));
      const auto& labels = groups[node];
      int total = 0, best = 0;
      uint16_t majority = 0;
      for (const auto& [label, n] : labels) {
        total += n;
        if (n > best) best = n, majority = label;
      }
      EXPECT_EQ(level.cells[b], static_cast<uint32_t>(total));
      EXPECT_EQ(level.label[b], majority);
      // The box's occupancy is its node's: the maximum of the children's.
      const octomap::OcTreeKey key(level.key[3 * b] + (1 << (shift - 1)), level.key[3 * b + 1] + (1 << (shift - 1)),
                                   level.key[3 * b + 2] + (1 << (shift - 1)));
      EXPECT_EQ(level.log_odds[b], tree.search(key, level.depth)->getLogOdds());
      cells += level.cells[b];
      if (b > 0) {
        EXPECT_LT(morton(&level.key[3 * (b - 1)]), morton(&level.key[3 * b]));
      }
    }
    EXPECT_EQ(cells, t.size());
    EXPECT_TRUE(level.changed.empty());
  }
  EXPECT_LE(levels.back().size(), options.max_boxes);
  EXPECT_GT(levels[levels.size() - 2].size(), options.max_boxes) << "one level more than needed";
  options.max_boxes = t.size();
  EXPECT_TRUE(levelsOfDetail(tree, options).empty()) << "a map small enough needs no coarser level";
}

TEST(ViewMapDiff, RemovedCellsAreTheOccupiedOnesTheUpdateCleared) {
  const test::ViewMaps& m = viewMaps();
  const CellTable before = occupiedCells(m.before), after = occupiedCells(m.after);
  const CellTableDiff d = diffCellTables(m.before, before, m.after, after);
  size_t removed = 0, leaving_cells = 0, leaving_removed = 0;
  for (size_t i = 0; i < before.size(); ++i) {
    const octomap::OcTreeKey key(before.key[3 * i], before.key[3 * i + 1], before.key[3 * i + 2]);
    const auto* node = m.after.search(key);
    const bool gone = !node || !m.after.isNodeOccupied(node);
    EXPECT_EQ(d.first[i] == CellChange::Removed, gone);
    removed += gone;
    if (before.label[i] == labelClass(test::kLeavingCar) && before.instance[i] == labelInstance(test::kLeavingCar)) {
      ++leaving_cells;
      leaving_removed += gone;
    }
    if (d.first_match[i] != CellTableDiff::kNoMatch) {
      EXPECT_EQ(d.second_match[d.first_match[i]], i);
    }
  }
  EXPECT_EQ(d.summary.removed, removed);
  EXPECT_EQ(d.summary.kept + d.summary.removed, before.size());
  size_t added = 0;
  for (CellChange c : d.second) added += c == CellChange::Added;
  EXPECT_EQ(d.summary.added, added);
  ASSERT_GT(leaving_cells, 10u);
  EXPECT_GT(leaving_removed, leaving_cells / 2) << "C-NDT-OM clears the car that left";
  ASSERT_FALSE(d.summary.removed_objects.empty());
  const RemovedObject& first = d.summary.removed_objects.front();
  EXPECT_EQ(first.kind, RemovedObject::Kind::Instance);
  EXPECT_EQ(first.label, labelClass(test::kLeavingCar));
  EXPECT_EQ(first.instance, labelInstance(test::kLeavingCar));
  EXPECT_EQ(first.cells, leaving_cells);
  EXPECT_EQ(first.removed, leaving_removed);
  EXPECT_NEAR(first.centre.x(), 16.0, 2.5);
  EXPECT_NEAR(first.centre.y(), -4.0, 1.0);
  EXPECT_EQ(diffMaps(m.before, m.after).removed, removed);

  // The levels of detail know where something changed below them.
  LodOptions options;
  options.max_boxes = 64;
  const auto levels = levelsOfDetail(m.before, options, &d.first);
  ASSERT_FALSE(levels.empty());
  for (const LodLevel& level : levels) {
    size_t changed = 0;
    for (size_t b = 0; b < level.size(); ++b) {
      EXPECT_LE(level.changed[b], level.cells[b]);
      changed += level.changed[b];
    }
    EXPECT_EQ(changed, removed) << "every removed cell counts once per level, depth " << level.depth;
  }
}

TEST(ViewMapDiff, MapsOfDifferentResolutionsAreRefused) {
  EXPECT_THROW(diffMaps(viewMaps().before, ClusteredNdtOcTree(0.6)), std::invalid_argument);
}

TEST(ViewMapDiff, AMapAgainstItselfChangesNothing) {
  const MapDiff d = diffMaps(viewMaps().before, viewMaps().before);
  EXPECT_EQ(d.removed, 0u);
  EXPECT_EQ(d.added, 0u);
  EXPECT_EQ(d.kept, occupiedCells(viewMaps().before).size());
  EXPECT_TRUE(d.removed_objects.empty());
}

}  // namespace
}  // namespace cndt::view
