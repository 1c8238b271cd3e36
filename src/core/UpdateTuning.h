#pragma once
// Work sizes of the parallel scan update. They decide how work is cut into
// tasks, never what is computed: every result is merged in a fixed order,
// so any value gives the same map (only the speed changes). Chosen on the
// KITTI frames at 0.2 m and 0.6 m with bench_stages.

#include <cstddef>

namespace cndt::tuning {

/// Below this many local cells the rays are cast on one thread (the tasks'
/// tables would cost more than they save).
constexpr size_t kSerialRayCells = 256;
/// Local cells per ray-casting task.
constexpr size_t kRayCellsPerTask = 64;
/// Local cells per task when inverting the scan's own Gaussians.
constexpr size_t kScanGaussiansPerTask = 1024;
/// Morton ranges per thread when merging the threads' ray tables, and when
/// the cluster step scans the update list.
constexpr size_t kPartsPerThread = 8;
/// Below this many cell updates the tree walk and the cluster step's scans
/// run on one thread.
constexpr size_t kSerialUpdates = 4096;
/// The parallel tree walk cuts the update list into subtrees of at most
/// max(kMinUpdatesPerWalkTask, n / (kWalkTasksPerThread threads)) updates ...
constexpr size_t kMinUpdatesPerWalkTask = 512;
constexpr size_t kWalkTasksPerThread = 16;
/// ... or of this many levels above the leaves, whichever comes first.
constexpr unsigned kWalkTaskLevels = 4;
/// A child's updates are found by binary search in ranges longer than this,
/// by a linear scan in shorter ones. The scan reads the records in order,
/// as the walk will, where the search's probes miss the cache one by one:
/// 1024 took the walk from 24 to 21.5 ms a scan at 0.2 m (64 before).
constexpr ptrdiff_t kLinearChildScan = 1024;

}  // namespace cndt::tuning
