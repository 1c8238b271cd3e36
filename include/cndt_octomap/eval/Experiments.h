#pragma once
// The paper's experiments on logged sequences, end to end: read the scans,
// build the map of one variant exactly as `cndt map` does, measure it. The
// pieces (insertScan and the metrics) are usable on their own; these
// runners only compose them. Nothing here prints: progress goes to a
// callback, which may throw to stop a run.
//
// Sequences are anything cndt::io::openScanSource opens (SemanticKITTI
// folders, PCD folders, ...) with labels in the SemanticKITTI encoding.

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <octomap/Pointcloud.h>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/eval/DynamicDensity.h"
#include "cndt_octomap/eval/Lifelong.h"
#include "cndt_octomap/eval/MapVariant.h"
#include "cndt_octomap/eval/PointAccuracy.h"
#include "cndt_octomap/eval/PointClassification.h"
#include "cndt_octomap/eval/Scoring.h"

namespace cndt::eval {

/// Which scans of a sequence to use, by 0-based position: first..last
/// (inclusive, clipped to the sequence) every `step`.
struct ScanSelection {
  size_t first = 0;
  size_t last = std::numeric_limits<size_t>::max();
  size_t step = 1;
  /// The positions selected in a sequence of `scan_count` scans; throws
  /// std::invalid_argument for step 0 or first beyond the end.
  std::vector<size_t> positions(size_t scan_count) const;
};

/// How a dynamic run scores the final map (Scoring.h): one ground truth,
/// the cell rule always, the benchmark's 5 cm rule unless switched off.
struct ScoringSettings {
  GroundTruthRule ground_truth;  ///< the benchmark's by default: 0-50 m, every class
  bool benchmark_rule = true;    ///< the 5 cm rule (holds every kept point in memory)
  double radius_m = 0.05;        ///< its distance to the nearest output point (m)
  ClassifySettings classify;     ///< the keep/remove decision (its threads come from RunSettings)
  /// Per-point masks: score only where 1. Auto takes SEQUENCE/fov_mask when
  /// the sequence has one; Folder takes mask_folder.
  enum class Mask { Auto, Off, Folder } mask = Mask::Auto;
  std::string mask_folder;
};

struct RunSettings {
  double resolution_m = 0.6;  ///< edge of the finest cell (m)
  unsigned threads = 1;       ///< threads of the map update and the point look-ups
  ScanSelection scans;        ///< of each sequence (both sequences of a lifelong run)
  bool accuracy = true;       ///< dynamic runs: the point-wise SA/DA pass (a second read of every scan)
  /// Every scan in its own sensor frame (for a sequence without poses.txt);
  /// false: the poses of the source.
  bool identity_pose = false;
  /// KITTI sequences whose velodyne/ holds only the first scans
  /// (io::SourceOptions::partial_sequence).
  bool partial_sequence = false;
  LifelongSettings lifelong;
  ScoringSettings scoring;  ///< dynamic runs
};

/// A new empty map set up for the variant.
std::unique_ptr<ClusteredNdtOcTree> makeMap(const MapVariant& variant, double resolution_m, unsigned threads);

/// Inserts one labelled scan (world frame) as `cndt map` does; the map
/// applies its sensor model's range limits in every mode. Labels may be
/// empty (an unlabelled scan).
void insertScan(ClusteredNdtOcTree& map, const octomap::Pointcloud& points, const std::vector<uint32_t>& labels,
                const octomap::point3d& origin);

/// Called after each scan a runner inserts or evaluates, with the count
/// done so far within the run.
using ScanCallback = std::function<void(size_t done)>;

/// One dynamic object's removal under both rules.
struct ObjectScore {
  uint32_t label = 0;             ///< class | instance << 16
  size_t points = 0;              ///< its dynamic ground-truth points
  size_t removed_cell = 0;        ///< removed by the cell rule
  size_t removed_benchmark = 0;   ///< removed by the benchmark rule (0 when not measured)
};

struct DynamicRun {
  size_t scans = 0;             ///< scans inserted
  DensityResult density;
  bool accuracy_measured = false;
  AccuracyCounts accuracy;      ///< the cell rule
  bool benchmark_measured = false;
  AccuracyCounts benchmark;     ///< the benchmark's 5 cm rule
  size_t residual_dynamic_cells = 0;
  std::vector<ObjectScore> objects;  ///< per dynamic object, by instance then class
  std::string mask_folder;      ///< the masks the ground truth was restricted to ("" none)
  size_t output_points = 0;     ///< points the final map keeps, over the scans
  double map_seconds = 0.0;     ///< building the map
  /// With pose refinement: scans registered, scans that kept the carried
  /// correction, and the correction of the last scan (world frame).
  size_t scans_refined = 0, scans_rejected = 0;
  Eigen::Isometry3d final_correction = Eigen::Isometry3d::Identity();
  double eval_seconds = 0.0;    ///< the SA/DA pass
};

/// Builds the variant's map of `sequence` and measures dynamic-cell density
/// and (settings.accuracy) over the same scans: each scan's points are
/// classified by the final map (classifyPoints); the kept ones form the
/// output cloud; the ground truth (settings.scoring) is scored by the cell
/// rule and the benchmark rule, with residual dynamic cells and per-object
/// removal. Throws cndt::InputError for unreadable input, a sequence
/// without labels, or a mask folder that does not fit it.
DynamicRun runDynamicEvaluation(const std::string& sequence, const MapVariant& variant,
                                const RunSettings& settings, const ScanCallback& progress = {});

struct LifelongRun {
  size_t scans_before = 0, scans_after = 0;
  std::vector<DepartedObject> departed;
  std::vector<StayingObject> staying;
  std::vector<ArrivedObject> arrived;
  std::vector<LifelongScan> curve;  ///< one entry per scan of the update
  size_t damaged_staying = 0;
  double box_margin_m = 0.0;
  double seconds = 0.0;
};

/// The totals of one lifelong run that the reports print: the per-run rows
/// and the per-variant summary are both made from these.
struct LifelongTotals {
  size_t departed_mapped = 0;   ///< departed objects with a cell before the update
  size_t departed_seen = 0;     ///< of those, whose former place was seen
  size_t departed_removed = 0;  ///< of the seen ones, removed by the end
  /// scansToRemove() of each removed one (removed only counts once its place
  /// was seen: an object gone before it was looked at says nothing of how
  /// fast the map forgets).
  std::vector<double> scans_to_remove;
  size_t residual_initial = 0;  ///< cells of the mapped departed objects before the update
  size_t residual_final = 0;    ///< of those, left after the last scan
  size_t staying_objects = 0;   ///< staying objects with a cell before the update
  size_t staying_cells = 0;
  size_t false_removed_final = 0;  ///< staying cells not occupied after the last scan
  size_t false_removed_max = 0;    ///< the most after any scan
  size_t arrived_cells = 0;
};
LifelongTotals lifelongTotals(const LifelongRun& run);

/// Builds the variant's map of `before`, then updates it scan by scan with
/// `after`, measuring after each scan against the ground truth of `after`
/// (objects.csv and boxes.csv in its folder, as `cndt sim` writes them; both
/// sequences in one world frame). Throws cndt::InputError when the ground
/// truth is missing or malformed.
LifelongRun runLifelongEvaluation(const std::string& before, const std::string& after,
                                  const MapVariant& variant, const RunSettings& settings,
                                  const ScanCallback& progress = {});

}  // namespace cndt::eval
