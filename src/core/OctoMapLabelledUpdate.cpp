// The OctoMap mode of a labelled scan: OctoMap's own occupancy update
// (the same free and occupied key sets, the same log-odds and clamps as
// OcTree), written by the NDT modes' tree walk so that the endpoint cells
// also collect the scan's labels and point moments.

#include <algorithm>

#include "NdtUpdate.h"
#include "TreeInternals.h"

namespace cndt {

void NdtUpdate::runOctoMapLabelled(const octomap::Pointcloud& points, const uint32_t* labels,
                                   const octomap::point3d& origin, double maxrange) {
  octomap::KeySet free_cells, occupied_cells;
  tree_.computeUpdate(points, origin, free_cells, occupied_cells, maxrange);
  LocalGridLimits limits;
  limits.max_range_m = maxrange;
  const LocalNdtGrid grid = buildLocalNdtGrid(points, labels, origin, tree_.getResolution(), limits);
  detail::FlatKeyMap<int32_t> local_of(grid.cells.size() + 16);
  for (size_t i = 0; i < grid.cells.size(); ++i)
    local_of[detail::packKey(grid.cells[i].key)] = static_cast<int32_t>(i) + 1;

  const auto& index = tree_.internals_->cells;
  updates_.clear();
  updates_.reserve(free_cells.size() + occupied_cells.size());
  auto add = [&](const octomap::OcTreeKey& key, bool hit) {
    CellUpdate u;
    u.key = key;
    u.morton = mortonCode(key);
    const uint64_t packed = detail::packKey(key);
    if (hit) {
      u.hit_log_odds = tree_.prob_hit_log;
      const int32_t* local = local_of.find(packed);
      u.local_cell = local ? *local - 1 : -1;
    } else {
      u.other_log_odds = tree_.prob_miss_log;
    }
    auto* const* node = index.find(packed);
    u.node = node ? *node : nullptr;
    updates_.push_back(u);
  };
  for (const auto& k : free_cells) add(k, false);
  for (const auto& k : occupied_cells) add(k, true);
  std::sort(updates_.begin(), updates_.end(),
            [](const CellUpdate& a, const CellUpdate& b) { return a.morton < b.morton; });
  stats_.points_in = points.size();
  stats_.points_used = grid.points_used;
  stats_.points_skipped = grid.points_skipped;
  stats_.local_cells = grid.cells.size();
  writeToTree(grid, Clamp::OctoMap);
  tree_.last_stats_ = stats_;
  ++tree_.scan_count_;
}

}  // namespace cndt
