#include "cndt_octomap/eval/Experiments.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/Scan.h"
#include "cndt_octomap/sim/GroundTruth.h"

namespace cndt::eval {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::unique_ptr<io::ScanSource> openLabelled(const std::string& path, const RunSettings& settings) {
  io::SourceOptions options;
  if (settings.identity_pose) options.pose = io::SourceOptions::Pose::Identity;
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
  const auto source = openLabelled(sequence, settings);
  const std::vector<size_t> positions = selected(*source, sequence, settings.scans);
  auto map = makeMap(variant, settings.resolution_m, settings.threads);
  DynamicRun run;
  size_t done = 0;
  auto t = Clock::now();
  for (size_t position : positions) {
    const io::Scan scan = source->read(position);
    insertScan(*map, scan.points, scan.labels, scan.origin);
    ++run.scans;
    if (progress) progress(++done);
  }
  run.map_seconds = since(t);
  run.density = dynamicCellDensity(*map, run.scans);
  if (settings.accuracy) {
    t = Clock::now();
    AccuracySettings a;
    a.min_range_m = variant.sensor_model.min_range_m;
    a.max_range_m = variant.sensor_model.max_range_m;
    a.threads = settings.threads;
    for (size_t position : positions) {
      const io::Scan scan = source->read(position);
      if (!scan.labels.empty()) run.accuracy += countPointAccuracy(*map, scan.points, scan.labels, scan.origin, a);
      if (progress) progress(++done);
    }
    run.accuracy_measured = true;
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
  for (size_t position : first_positions) {
    const io::Scan scan = first->read(position);
    insertScan(*map, scan.points, scan.labels, scan.origin);
    ++run.scans_before;
    if (progress) progress(++done);
  }
  LifelongEvaluation evaluation(*map, truth, settings.lifelong);
  for (size_t position : second_positions) {
    const io::Scan scan = second->read(position);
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
