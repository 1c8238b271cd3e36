#pragma once
// State of a ClusteredNdtOcTree that is derived from its nodes and rebuilt
// on copy and load: the key -> node index of payload cells, used by the ray
// model on every traversed voxel instead of a root-to-leaf search.

#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <memory>

#include <vector>

#include "CellIndex.h"
#include "FlatKeyMap.h"
#include "NdtUpdate.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt {

struct ClusteredNdtOcTree::Internals {
  /// Every leaf that holds a payload. Payload nodes are never pruned or
  /// expanded, so their addresses stay valid until the payload is cleared
  /// or the node deleted, and both paths update this index.
  detail::CellIndex cells;

  // Scratch space of the per-scan update, kept so that a stream of scans
  // does not reallocate (not copied with the tree, never saved).
  LocalNdtGrid grid;  // the scan's local NDT grid
  LocalGridWorkspace grid_workspace;
  RayScratch serial_rays;
  tbb::enumerable_thread_specific<RayScratch> thread_rays;
  std::vector<const RayScratch*> ray_tables;  // the tables of the threads that cast rays
  std::vector<ScanGaussian> scan_gaussians;
  std::vector<CellUpdate> updates;
  /// The indices of the updates of cells with a payload or a hit, in order.
  std::vector<uint32_t> notable_updates;
  /// Members updated only through their cluster (not observed), in Morton
  /// order; applied after `updates`.
  std::vector<CellUpdate> via_cluster_updates, via_cluster_scratch;

  /// The task arena of `threads` threads (recreated when the count changes):
  /// the thread count is this tree's setting, never a process-wide one.
  tbb::task_arena& arena(unsigned threads) {
    if (!arena_ || arena_threads_ != threads) {
      // More threads than TBB will run add nothing, and asking for them
      // makes TBB print a warning on stderr from inside the library.
      const int concurrency = std::max(1, std::min(static_cast<int>(threads), tbb::info::default_concurrency()));
      arena_ = std::make_unique<tbb::task_arena>(concurrency);
      arena_threads_ = threads;
    }
    return *arena_;
  }

 private:
  std::unique_ptr<tbb::task_arena> arena_;
  unsigned arena_threads_ = 0;
};

}  // namespace cndt
