#include "cndt_octomap/eval/Experiments.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "cndt_octomap/Errors.h"
#include "cndt_octomap/eval/RadiusSearch.h"
#include "cndt_octomap/io/PointMask.h"
#include "cndt_octomap/io/Scan.h"
#include "cndt_octomap/registration/PoseRefiner.h"
#include "cndt_octomap/sim/GroundTruth.h"

namespace cndt::eval {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::unique_ptr<io::ScanSource> openLabelled(const std::string& path, const RunSettings& settings,
                                             const std::string& mask_folder = "") {
  io::SourceOptions options;
  if (settings.identity_pose) options.pose = io::SourceOptions::Pose::Identity;
  options.partial_sequence = settings.partial_sequence;
  options.mask_folder = mask_folder;
  auto source = io::openScanSource(path, options);
  if (!source->hasLabels())
    throw InputError(path, "has no labels: the evaluation needs SemanticKITTI labels (labels/*.label)");
  return source;
}

std::vector<size_t> selected(const io::ScanSource& source, const std::string& path, const ScanSelection& s) {
  try {
    return s.positions(source.size());
  } catch (const std::invalid_argument& e) {
    throw InputError(path, e.what());
  }
}

std::string maskFolderFor(const std::string& sequence, const ScoringSettings& s) {
  switch (s.mask) {
    case ScoringSettings::Mask::Off: return "";
    case ScoringSettings::Mask::Folder: return s.mask_folder;
    case ScoringSettings::Mask::Auto: break;
  }
  return io::findDefaultMaskFolder(sequence);
}

// A scan as the map takes it: with pose refinement, registered against the
// map first (refiner non-null), its correction kept in `corrections`.
io::Scan readForMap(const io::ScanSource& source, size_t position, const ClusteredNdtOcTree& map,
                    registration::PoseRefiner* refiner, std::vector<Eigen::Isometry3d>* corrections) {
  io::Scan scan = source.read(position);
  if (refiner) {
    const auto c = refiner->refine(map, scan.points, scan.origin, scan.T_world_sensor);
    if (corrections) corrections->push_back(c.correction);
  }
  return scan;
}

std::unique_ptr<registration::PoseRefiner> refinerFor(const MapVariant& variant, const ClusteredNdtOcTree& map) {
  if (!variant.refine_poses) return nullptr;
  return std::make_unique<registration::PoseRefiner>(registration::ScanMatchSettings::forMap(map));
}

// Both rules' decisions per object, merged by label (objectRemoval sorts them alike).
std::vector<ObjectScore> objectScores(const GroundTruthCloud& gt, const std::vector<uint8_t>& cell,
                                      const std::vector<uint8_t>* benchmark) {
  const auto by_cell = objectRemoval(gt, cell);
  std::vector<ObjectScore> out;
  for (const auto& o : by_cell) out.push_back({o.label, o.points, o.removed, 0});
  if (benchmark) {
    const auto by_benchmark = objectRemoval(gt, *benchmark);
    for (size_t i = 0; i < out.size(); ++i) out[i].removed_benchmark = by_benchmark[i].removed;
  }
  return out;
}

// The accuracy pass: every scan classified by the final map, its kept points
// into the output cloud, its ground-truth points with the cell rule's decision.
// With refined poses (corrections, one per position) a scan is classified
// where the map put it, while the output cloud and the benchmark rule stay
// in the input's frame, as a cleaned cloud is written (cndt clean); the
// residual cells are looked up with the ground truth where the map put it.
void scoreRun(const ClusteredNdtOcTree& map, const io::ScanSource& source, const std::vector<size_t>& positions,
              const std::vector<Eigen::Isometry3d>& corrections, const RunSettings& settings, DynamicRun& run,
              size_t& done, const ScanCallback& progress) {
  const ScoringSettings& s = settings.scoring;
  ClassifySettings classify = s.classify;
  classify.threads = settings.threads;
  RadiusSearch output(s.radius_m);
  GroundTruthCloud gt;
  GroundTruthCloud gt_in_map;  // the same points where the map put them (with corrections only)
  const bool corrected = !corrections.empty();
  std::vector<uint8_t> cell_kept;
  for (size_t k = 0; k < positions.size(); ++k) {
    const io::Scan scan = source.read(positions[k]);
    octomap::Pointcloud in_map;
    if (corrected) {
      in_map = scan.points;
      registration::moveRigidly(in_map, corrections[k]);
    }
    const std::vector<uint8_t> kept = classifyPoints(map, corrected ? in_map : scan.points, classify);
    for (size_t i = 0; i < kept.size(); ++i)
      if (kept[i]) {
        ++run.output_points;
        if (s.benchmark_rule) output.add(scan.points[i]);
      }
    if (!scan.labels.empty())
      for (size_t i : addGroundTruth(gt, scan.points, scan.labels, scan.origin, scan.mask, s.ground_truth)) {
        cell_kept.push_back(kept[i]);
        if (corrected) gt_in_map.points.push_back(in_map[i]);
      }
    if (progress) progress(++done);
  }
  run.accuracy = countAccuracy(gt, cell_kept);
  run.accuracy_measured = true;
  if (corrected) {
    gt_in_map.dynamic = gt.dynamic;
    gt_in_map.labels = gt.labels;
  }
  run.residual_dynamic_cells = residualDynamicCells(map, corrected ? gt_in_map : gt);
  std::vector<uint8_t> benchmark_kept;
  if (s.benchmark_rule) {
    output.build();
    // Points the map keeps are output points themselves: only the others are searched.
    benchmark_kept = keptByNearbyOutput(output, gt, cell_kept, settings.threads);
    run.benchmark = countAccuracy(gt, benchmark_kept);
    run.benchmark_measured = true;
  }
  run.objects = objectScores(gt, cell_kept, s.benchmark_rule ? &benchmark_kept : nullptr);
}

}  // namespace

std::vector<size_t> ScanSelection::positions(size_t scan_count) const {
  if (step == 0) throw std::invalid_argument("scan selection: step must be >= 1");
  if (first >= scan_count)
    throw std::invalid_argument("scan selection starts at " + std::to_string(first) + " but there are only " +
                                std::to_string(scan_count) + " scans");
  std::vector<size_t> out;
  const size_t end = std::min(last, scan_count - 1);
  for (size_t i = first; i <= end; i += step) out.push_back(i);
  return out;
}

std::unique_ptr<ClusteredNdtOcTree> makeMap(const MapVariant& variant, double resolution_m, unsigned threads) {
  auto map = std::make_unique<ClusteredNdtOcTree>(resolution_m);
  map->setUpdateMode(variant.mode);
  map->setSensorModel(variant.sensor_model);
  map->setClusteringSettings(variant.clustering);
  map->setThreadCount(threads);
  return map;
}

// The map applies its sensor model's range limits, in every mode.
void insertScan(ClusteredNdtOcTree& map, const octomap::Pointcloud& points, const std::vector<uint32_t>& labels,
                const octomap::point3d& origin) {
  if (labels.empty())
    map.insertPointCloud(points, origin);
  else
    map.insertPointCloud(points, labels, origin);
}

DynamicRun runDynamicEvaluation(const std::string& sequence, const MapVariant& variant,
                                const RunSettings& settings, const ScanCallback& progress) {
  DynamicRun run;
  if (settings.accuracy) run.mask_folder = maskFolderFor(sequence, settings.scoring);
  const auto source = openLabelled(sequence, settings, run.mask_folder);
  const std::vector<size_t> positions = selected(*source, sequence, settings.scans);
  auto map = makeMap(variant, settings.resolution_m, settings.threads);
  const auto refiner = refinerFor(variant, *map);
  std::vector<Eigen::Isometry3d> corrections;
  size_t done = 0;
  auto t = Clock::now();
  for (size_t position : positions) {
    const io::Scan scan = readForMap(*source, position, *map, refiner.get(), &corrections);
    insertScan(*map, scan.points, scan.labels, scan.origin);
    ++run.scans;
    if (progress) progress(++done);
  }
  run.map_seconds = since(t);
  if (refiner) {
    run.scans_refined = refiner->scansRefined();
    run.scans_rejected = refiner->scansRejected();
    if (!corrections.empty()) run.final_correction = corrections.back();
  }
  run.density = dynamicCellDensity(*map, run.scans);
  if (settings.accuracy) {
    t = Clock::now();
    scoreRun(*map, *source, positions, corrections, settings, run, done, progress);
    run.eval_seconds = since(t);
  }
  return run;
}

LifelongRun runLifelongEvaluation(const std::string& before, const std::string& after, const MapVariant& variant,
                                  const RunSettings& settings, const ScanCallback& progress) {
  const auto first = openLabelled(before, settings);
  const auto second = openLabelled(after, settings);
  const std::vector<size_t> first_positions = selected(*first, before, settings.scans);
  const std::vector<size_t> second_positions = selected(*second, after, settings.scans);
  // The ground truth of the later traversal says what left (InputError if absent).
  std::string truth_dir = after;
  if (!std::filesystem::is_directory(truth_dir)) truth_dir = std::filesystem::path(after).parent_path().string();
  const sim::GroundTruth truth = sim::readGroundTruth(truth_dir);

  const auto start = Clock::now();
  auto map = makeMap(variant, settings.resolution_m, settings.threads);
  LifelongRun run;
  size_t done = 0;
  // Each traversal brings its own pose error: a refiner of its own.
  auto refiner = refinerFor(variant, *map);
  for (size_t position : first_positions) {
    const io::Scan scan = readForMap(*first, position, *map, refiner.get(), nullptr);
    insertScan(*map, scan.points, scan.labels, scan.origin);
    ++run.scans_before;
    if (progress) progress(++done);
  }
  LifelongEvaluation evaluation(*map, truth, settings.lifelong);
  refiner = refinerFor(variant, *map);
  for (size_t position : second_positions) {
    const io::Scan scan = readForMap(*second, position, *map, refiner.get(), nullptr);
    insertScan(*map, scan.points, scan.labels, scan.origin);
    evaluation.addScan(*map, scan.points, scan.origin);
    ++run.scans_after;
    if (progress) progress(++done);
  }
  run.departed = evaluation.departed();
  run.staying = evaluation.staying();
  run.arrived = evaluation.arrived();
  run.curve = evaluation.scans();
  run.damaged_staying = evaluation.damagedStayingObjects();
  run.box_margin_m = evaluation.boxMarginM();
  run.seconds = since(start);
  return run;
}

}  // namespace cndt::eval
