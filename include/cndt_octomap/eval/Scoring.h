#pragma once
// Scoring a cleaned map against ground truth, by two rules that share one
// ground truth and differ only in when a ground-truth point counts as kept:
//
//   benchmark rule  the DynamicMap Benchmark's (Zhang et al. 2023): kept when
//                   the method's output cloud holds a point within 5 cm of it
//                   (RadiusSearch over the output);
//   cell rule       stricter: kept when the map keeps the point itself
//                   (classifyPoints: its own cell is occupied).
//
//   SA = kept static points / static points
//   DA = removed dynamic points / dynamic points
//   AA = sqrt(SA * DA)
//
// The ground truth of the benchmark: every point within 50 m of its scan's
// sensor; dynamic = SemanticKITTI's moving classes 252-259, every other
// class static (0 unlabelled and 1 outlier included). A per-point mask
// (e.g. the camera's field of view, where annotations exist) restricts it
// further; classes can be left out.
//
// Also measured on the same ground truth: residual dynamic cells (occupied
// cells that hold dynamic ground-truth points and no static one) and the
// removal of each dynamic object (its points and the share removed).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/Pointcloud.h>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/eval/PointAccuracy.h"

namespace cndt::eval {

/// Which points of a scan are ground truth.
struct GroundTruthRule {
  /// Points closer to their scan's sensor are left out (m).
  double min_range_m = 0.0;
  /// Points farther from their scan's sensor are left out (m); the
  /// benchmark's 50 m. 0 or less: no limit.
  double max_range_m = 50.0;
  /// Classes left out of the ground truth (none by default; the old cell
  /// rule of this project left out 0 and 1).
  std::vector<uint16_t> ignored_classes;
};

/// Ground-truth points of a whole sequence, in the world frame.
struct GroundTruthCloud {
  octomap::Pointcloud points;
  std::vector<uint8_t> dynamic;  ///< 1: a dynamic point, 0: static
  /// SemanticKITTI labels (class | instance << 16), one per point, or empty
  /// when the ground truth has none (then there are no per-object figures).
  std::vector<uint32_t> labels;

  size_t size() const { return points.size(); }
  /// Throws std::invalid_argument unless dynamic (and labels, if any) have
  /// one entry per point.
  void check() const;
};

/// Appends the points of one labelled scan that `rule` takes as ground
/// truth: within the range limits of `origin`, where `mask` is 1 (an empty
/// mask: everywhere), of a class not ignored. Returns the indices of the
/// scan's points taken, in order (to pick the scan's other per-point data
/// for them). Throws std::invalid_argument when labels or a non-empty mask
/// differ in size from the points.
std::vector<size_t> addGroundTruth(GroundTruthCloud& gt, const octomap::Pointcloud& points,
                                   const std::vector<uint32_t>& labels, const octomap::point3d& origin,
                                   const std::vector<uint8_t>& mask, const GroundTruthRule& rule);

/// SA/DA counts of `kept` (1 kept, one per ground-truth point). Throws
/// std::invalid_argument for a size mismatch.
AccuracyCounts countAccuracy(const GroundTruthCloud& gt, const std::vector<uint8_t>& kept);

/// The benchmark rule's decisions: 1 where `output` (built) holds a point
/// within its radius of the ground-truth point.
class RadiusSearch;
std::vector<uint8_t> keptByNearbyOutput(const RadiusSearch& output, const GroundTruthCloud& gt, unsigned threads = 1);
/// The same when the ground-truth points with `in_output` 1 are known to be
/// points of the output themselves (the cell rule kept them): those are kept
/// without a search, only the others are looked up. Throws
/// std::invalid_argument for a size mismatch.
std::vector<uint8_t> keptByNearbyOutput(const RadiusSearch& output, const GroundTruthCloud& gt,
                                        const std::vector<uint8_t>& in_output, unsigned threads = 1);

/// One dynamic object: the dynamic ground-truth points of one label (class
/// and instance; instance 0 pools a class's points without an instance).
struct ObjectRemoval {
  uint32_t label = 0;  ///< class | instance << 16
  size_t points = 0;
  size_t removed = 0;
  double removedShare() const { return points ? static_cast<double>(removed) / static_cast<double>(points) : 0.0; }
};

/// Per dynamic object, sorted by label (instance, then class); empty when
/// the ground truth has no labels. Throws std::invalid_argument for a size
/// mismatch.
std::vector<ObjectRemoval> objectRemoval(const GroundTruthCloud& gt, const std::vector<uint8_t>& kept);

/// Occupied leaves of `map` that hold dynamic ground-truth points and no
/// static one: what the map keeps of the moving world, in cells.
size_t residualDynamicCells(const ClusteredNdtOcTree& map, const GroundTruthCloud& gt);

}  // namespace cndt::eval
