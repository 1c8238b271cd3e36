#pragma once
// The scans the benchmarks run on, loaded once.

#include <octomap/Pointcloud.h>

#include <cstdint>
#include <string>
#include <vector>

namespace cndt::bench {

struct ScanSet {
  std::string name;
  std::vector<octomap::Pointcloud> points;         ///< world frame, all points
  std::vector<octomap::Pointcloud> points_in_range;  ///< 2.5-120 m, what OcTree is given
  std::vector<std::vector<uint32_t>> labels;       ///< empty vectors when unlabelled
  std::vector<octomap::point3d> origins;
  size_t totalPoints() const;
};

/// The six real KITTI frames of ../shared/data/semantickitti/sequences/00
/// (about 124,000 points each). No ground-truth poses ship with them; the
/// vehicle moves about 0.7 m per frame, so frame k is placed 0.7 k m ahead.
const ScanSet& kittiScans();
/// Frames 0-2 of the same sequence with their SemanticKITTI labels.
const ScanSet& kittiLabelledScans();

/// Peak resident set size of this process (bytes).
size_t peakRssBytes();
/// Current resident set size of this process (bytes).
size_t currentRssBytes();
/// Starts a new peak-RSS window: the kernel's high-water mark (VmHWM) is set
/// back to the current RSS. False where the kernel refuses (not Linux, or
/// /proc/self/clear_refs not writable); the mark then counts from the start.
bool resetPeakRss();
/// The kernel's resident high-water mark since the start or the last
/// resetPeakRss() (bytes; 0 if /proc/self/status cannot be read).
size_t peakRssSinceReset();

}  // namespace cndt::bench
