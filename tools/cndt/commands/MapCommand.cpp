// cndt map INPUT... -o MAP.ot: builds (or, with --update, continues) a map
// from point-cloud logs. The pipeline: check the output can be written, set
// up the tree, open and check every input, insert the chosen scans in
// order, write the map crash-safely, print the summary.

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "Command.h"
#include "Console.h"
#include "Interrupt.h"
#include "MapBuild.h"
#include "MapStatistics.h"
#include "OutputPath.h"
#include "Progress.h"
#include "StagedFolder.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/Scan.h"
#include "cndt_octomap/localization/TumTrajectory.h"
#include "cndt_octomap/registration/PoseRefiner.h"
#include "options/ClusteringOptions.h"
#include "options/FrameRange.h"
#include "options/NumberChecks.h"
#include "options/SensorModelOptions.h"
#include "options/ThreadOptions.h"

namespace cndt::cli {
namespace {

// ---- step 1: the tree ---------------------------------------------------------

// A map saved by ClusteredNdtOcTree carries its settings; one of OctoMap's
// own files (.bt, an octomap::OcTree .ot) holds occupancy only, and is
// continued with this command's defaults.
bool carriesSettings(const std::string& map_path) {
  std::ifstream in(map_path, std::ios::binary);
  std::string line;
  for (int i = 0; i < 100 && std::getline(in, line); ++i) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("id ", 0) == 0) return line.substr(3) == "ClusteredNdtOcTree";
    if (line == "data") break;
  }
  return false;
}

std::unique_ptr<ClusteredNdtOcTree> setUpTree(const MapArguments& a) {
  std::unique_ptr<ClusteredNdtOcTree> tree;
  if (!a.update.empty()) {
    tree = readClusteredNdtOcTree(a.update);  // FileError / MapFormatError name the file
    if (a.resolution_option->count() > 0 && std::abs(a.resolution_m - tree->getResolution()) > 1e-9)
      throw UsageError("--resolution " + formatNumber(a.resolution_m) + ": " + a.update + " has resolution " +
                       formatNumber(tree->getResolution()) + " m, and a map's resolution cannot change");
    if (a.mode_option->count() > 0) {
      const UpdateMode saved = tree->getUpdateMode(), asked = updateModeFromString(a.mode);
      // Allowed (the cells carry what every mode needs), but it changes how
      // the map behaves from here on: say so rather than switch silently.
      if (asked != saved)
        printWarning("--mode " + a.mode + ": " + a.update + " was built in " + toString(saved) +
                     " mode; the scans of this run and the map written go on in " + a.mode + " mode");
      tree->setUpdateMode(asked);
    }
  } else {
    tree = std::make_unique<ClusteredNdtOcTree>(effectiveResolution(a));
    tree->setUpdateMode(updateModeFromString(a.mode));
  }
  const bool keep = !a.update.empty() && carriesSettings(a.update);
  const NdtSensorModel base = a.cleaning ? NdtSensorModel::cleaning() : NdtSensorModel::kitti();
  tree->setSensorModel(a.sensor.apply(keep ? tree->getSensorModel() : base));
  tree->setClusteringSettings(a.clustering.apply(keep ? tree->getClusteringSettings() : ClusteringSettings{}));
  tree->setThreadCount(a.threads.threads());
  return tree;
}

// ---- step 2: the inputs ----------------------------------------------------------

std::vector<Input> openInputs(const MapArguments& a) {
  io::SourceOptions options;
  options.use_labels = !a.no_labels;
  options.partial_sequence = a.partial_sequence;
  options.pose = a.pose == "identity" ? io::SourceOptions::Pose::Identity : io::SourceOptions::Pose::FromSource;
  std::vector<Input> inputs;
  for (const std::string& path : a.inputs) {
    Input in;
    in.path = path;
    try {
      in.source = io::openScanSource(path, options);
    } catch (const InputError& e) {
      // The reader cannot know the option that helps; the command can.
      if (e.path().size() >= 9 && e.path().compare(e.path().size() - 9, 9, "poses.txt") == 0 &&
          e.problem().find("does not exist") != std::string::npos) {
        if (const std::string note = unfinishedSimulationNote(path); !note.empty()) throw InputError(path, note);
        throw InputError(e.path(), "does not exist: the sequence has no poses; pass --pose identity to map "
                                   "every scan in its own sensor frame");
      }
      if (e.problem().find("open it as a partial sequence") != std::string::npos)
        throw InputError(e.path(), e.problem() + ": pass --partial-sequence");
      throw;
    }
    try {
      in.positions = a.frames.select(in.source->size());
    } catch (const std::out_of_range& e) {
      throw InputError(path, e.what());
    }
    inputs.push_back(std::move(in));
  }
  return inputs;
}

// ---- step 3: one scan ------------------------------------------------------------

void insertScan(ClusteredNdtOcTree& tree, Input& in, io::Scan scan, Totals& totals,
                registration::PoseRefiner* refiner) {
  totals.points_read += scan.points.size() + scan.skipped_nonfinite;
  totals.points_nonfinite += scan.skipped_nonfinite;
  if (scan.skipped_nonfinite > 0) {
    in.nonfinite_points += scan.skipped_nonfinite;
    if (in.scans_with_nonfinite++ == 0) in.first_nonfinite_file = scan.source;
  }
  if (scan.points.size() == 0) {
    ++totals.scans_empty;
    printWarning(scan.source + ": the scan has no finite points; skipped");
    // One correction per scan read, so that others can line them up.
    if (refiner) totals.corrections.push_back(refiner->correction());
    return;
  }
  if (refiner) {
    const auto refine_start = std::chrono::steady_clock::now();
    const registration::ScanCorrection c = refiner->refine(tree, scan.points, scan.origin, scan.T_world_sensor);
    totals.corrections.push_back(c.correction);
    totals.refine_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - refine_start).count();
  }
  totals.poses.push_back(scan.T_world_sensor);
  totals.frames.push_back(scan.index);
  const auto start = std::chrono::steady_clock::now();
  // The tree applies the range limits, in every mode.
  if (!scan.labels.empty())
    tree.insertPointCloud(scan.points, scan.labels, scan.origin);
  else
    tree.insertPointCloud(scan.points, scan.origin);
  totals.points_used += tree.lastScanStats().points_used;
  totals.points_out_of_range += tree.lastScanStats().points_skipped;
  totals.update_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++totals.scans_inserted;
}

// ---- step 5: the summary -----------------------------------------------------------

void printSummary(const MapArguments& a, const ClusteredNdtOcTree& tree, const std::vector<Input>& inputs,
                  const Totals& t, double total_s) {
  const MapStatistics s = computeMapStatistics(tree);
  std::ostream& out = std::cout;
  out << "map:      " << a.output << " (" << toString(tree.getUpdateMode()) << ", resolution "
      << formatNumber(tree.getResolution()) << " m";
  if (!a.update.empty()) out << ", continued from " << a.update;
  out << ")\n";
  out << "scans:    " << t.scans_inserted << " inserted from " << inputs.size()
      << (inputs.size() == 1 ? " input" : " inputs");
  if (t.scans_empty > 0) out << ", " << t.scans_empty << " without finite points skipped";
  out << "; " << tree.scanCount() << " in the map\n";
  out << "points:   " << t.points_read << " read, " << t.points_used << " used, "
      << (t.points_out_of_range + t.points_nonfinite) << " skipped (" << t.points_out_of_range
      << " out of range, " << t.points_nonfinite << " NaN/Inf)\n";
  if (!t.corrections.empty()) {
    const Eigen::Isometry3d& last = t.corrections.back();
    const Eigen::Vector3d o = t.poses.back().translation();
    const Eigen::Vector3d given = last.inverse() * o;
    char line[160];
    std::snprintf(line, sizeof(line), "%.2f m and %.2f deg at the last scan", (o - given).norm(),
                  Eigen::AngleAxisd(last.linear()).angle() * 180.0 / 3.14159265358979323846);
    out << "poses:    refined against the map, " << t.scans_refined << " registered, " << t.scans_rejected
        << " kept the carried correction; correction " << line << " (" << formatDuration(t.refine_s) << ")\n";
  }
  out << "cells:    " << s.nodes << " nodes, " << s.leaves << " leaves, " << s.occupied_leaves << " occupied, "
      << s.payload_cells << " with payload\n";
  out << "clusters: " << s.clusters << " (largest " << s.largest_cluster << " cells)\n";
  out << "memory:   " << formatBytes(static_cast<double>(s.memory_bytes)) << " (" << s.memory_bytes
      << " bytes)\n";
  char rate[64];
  std::snprintf(rate, sizeof(rate), "%.2f", total_s > 0.0 ? t.scans_inserted / total_s : 0.0);
  out << "time:     " << formatDuration(total_s) << " (" << rate << " scans/s; map update "
      << formatDuration(t.update_s) << ")\n";
  out.flush();
}

// ---- step 4: every scan of every input, in order ------------------------------------

bool insertAll(ClusteredNdtOcTree& tree, std::vector<Input>& inputs, Totals& totals, bool quiet,
               registration::PoseRefiner* refiner) {
  size_t total = 0;
  for (const Input& in : inputs) total += in.positions.size();
  installInterruptHandler();
  ScanProgress progress(total, ScanProgress::styleFor(quiet), "map");
  size_t done = 0;
  for (Input& in : inputs) {
    for (size_t position : in.positions) {
      if (interruptRequested()) {
        progress.finish();
        reportInterrupted("after " + std::to_string(done) + " of " + std::to_string(total) + " scans");
        return false;
      }
      insertScan(tree, in, in.source->read(position), totals, refiner);
      progress.update(++done);
    }
  }
  progress.finish();
  // A signal during the last scan: still nothing written, as promised.
  if (interruptRequested()) {
    reportInterrupted("after all " + std::to_string(total) + " scans, before writing");
    return false;
  }
  if (refiner) {
    totals.scans_refined = refiner->scansRefined();
    totals.scans_rejected = refiner->scansRejected();
  }
  for (const Input& in : inputs)
    if (in.nonfinite_points > 0)
      printWarning(in.path + ": skipped " + std::to_string(in.nonfinite_points) + " NaN/Inf points in " +
                   std::to_string(in.scans_with_nonfinite) + " of " + std::to_string(in.positions.size()) +
                   " scans (first in " + in.first_nonfinite_file + ")");
  return true;
}

// The poses the scans were inserted with, in TUM format; the time stamp is
// the frame index within its input (the logs carry no common clock).
void writeTrajectory(const std::string& path, const Totals& t, bool refined) {
  std::vector<localization::StampedPose> poses;
  for (size_t i = 0; i < t.poses.size(); ++i) poses.push_back({static_cast<double>(t.frames[i]), t.poses[i]});
  localization::writeTumTrajectory(
      path, poses,
      std::string("sensor poses the scans were inserted with") +
          (refined ? ", refined against the map (cndt map --refine-poses)" : ", as given") +
          "\ntimestamp: frame index; tx ty tz qx qy qz qw: sensor to world");
}

int runMap(const MapArguments& a) {
  installInterruptHandler();
  setInterruptOutputs("map", {a.output, a.trajectory});
  if (extensionOf(a.output) != ".ot")
    throw UsageError("-o " + a.output +
                     ": a map is written as .ot (export it to .bt, .pcd or .ply with `cndt export`)");
  checkOutputWritable(a.output);
  if (!a.trajectory.empty()) checkOutputWritable(a.trajectory);
  auto tree = setUpTree(a);
  std::vector<Input> inputs = openInputs(a);
  if (tree->getUpdateMode() != UpdateMode::ClusteredNdtOm && a.clustering.anyGiven())
    printWarning(std::string("clustering options have no effect in ") + toString(tree->getUpdateMode()) +
                 " mode");

  if (!a.quiet)
    for (const Input& in : inputs)
      std::cerr << "cndt map: " << in.source->describe() << ", inserting " << in.positions.size() << "\n";

  const auto start = std::chrono::steady_clock::now();
  Totals totals;
  const auto refiner = makePoseRefiner(a, *tree);
  if (!insertAll(*tree, inputs, totals, a.quiet, refiner.get())) return kExitInterrupted;
  checkNotEmpty(a, *tree, totals);

  tree->write(a.output);  // crash-safe: the old file stays until the new one is complete
  if (!a.trajectory.empty()) writeTrajectory(a.trajectory, totals, refiner != nullptr);
  reportInterruptDuringWrite();
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!a.quiet) printSummary(a, *tree, inputs, totals, total_s);
  return kExitOk;
}

void addInputOption(CLI::App& app, MapArguments* a) {
  app.add_option("INPUT", a->inputs,
                 "Point-cloud logs, inserted in the order given: a SemanticKITTI/KITTI sequence folder "
                 "(velodyne/, optional labels/, poses.txt, calib.txt), a folder of .pcd files (DynamicMap "
                 "layout with pcd/ included), a .pcd file, an OctoMap .graph, a log2graph text log, or an "
                 "x y z scan (.dat/.txt/.xyz, optionally .bz2)")
      ->required()
      ->type_name("PATH")
      ->default_str("");
}

void addBuildOptions(CLI::App& app, MapArguments* a, bool cleaning_default) {
  a->mode_option = app.add_option("--mode", a->mode,
                                  "Update model: octomap (OctoMap's own, node for node an octomap::OcTree), "
                                  "ndt-om (NDT-OM, Saarinen et al. 2013) or c-ndt-om (clustered NDT-OM). With "
                                  "--update: the map's saved mode unless given")
                       ->check(CLI::IsMember({"octomap", "ndt-om", "c-ndt-om"}))
                       ->capture_default_str();
  a->resolution_option = app.add_option("-r,--resolution", a->resolution_m,
                                        "Edge of the finest cell (m). With --update: the map's own, which "
                                        "cannot change")
                             ->check(positiveNumber())
                             ->capture_default_str();
  a->frames.addTo(app);
  app.add_option("--pose", a->pose,
                 "Where scan poses come from: source (KITTI poses.txt with calib.txt, PCD VIEWPOINT, "
                 ".graph/log2graph node poses) or identity (every scan in its own sensor frame, sensor at "
                 "the origin; for a KITTI sequence without poses.txt)")
      ->check(CLI::IsMember({"source", "identity"}))
      ->capture_default_str();
  app.add_flag("--no-labels", a->no_labels,
               "Ignore label files and label fields: every scan is inserted unlabelled (no clusters form)");
  app.add_flag("--partial-sequence", a->partial_sequence,
               "Open KITTI sequences as partial sequences: velodyne/ holds only the first scans, and poses.txt may "
               "have more lines than there are scans (each scan takes the line of its frame number)");
  app.add_flag("--allow-empty", a->allow_empty,
               "Write the map even when no point went into it (every point NaN/Inf or out of range); "
               "without it that is an error");
  app.add_option("--update", a->update,
                 "Continue this saved map (lifelong mapping): its mode and settings are kept unless given on "
                 "the command line (a --mode other than the map's own is warned about). An OctoMap .bt or "
                 "octomap::OcTree .ot continues in octomap mode (unless --mode is given) with this command's "
                 "defaults. The file is not modified unless -o names it")
      ->type_name("EXISTING.ot");
  a->threads.addTo(app);
  app.add_flag("-q,--quiet", a->quiet, "No progress and no summary (errors and warnings still go to stderr)");
  if (cleaning_default) {
    a->cleaning = true;
    app.add_flag_callback(
        "--map-defaults", [a] { a->cleaning = false; },
        "Build the map with `cndt map`'s defaults (0.6 m, the mapping sensor model, no pose refinement) "
        "instead of the cleaning settings");
  } else {
    app.add_flag("--cleaning", a->cleaning,
                 "The settings recommended for removing dynamic objects (docs/cleaning.md): resolution 0.2 m "
                 "(unless -r), p_miss 0.49 and free clamp -30 (unless given), and --refine-poses");
  }
  app.add_flag("--refine-poses", a->refine_poses,
               "Register each scan against the map built so far (NDT, point to distribution) before inserting "
               "it, starting from its given pose; the correction carries to the next scan. On with the cleaning "
               "settings");
  app.add_flag("--no-refine-poses", a->no_refine_poses, "Insert every scan at its given pose");
  app.add_option("--trajectory", a->trajectory,
                 "Write the sensor pose each scan was inserted with (refined or as given) in TUM format: "
                 "frame index, tx ty tz qx qy qz qw")
      ->type_name("FILE.txt");
  a->sensor.addTo(app);
  a->clustering.addTo(app);
}

CommandRunner setupMap(CLI::App& app) {
  auto a = std::make_shared<MapArguments>();
  addInputOption(app, a.get());
  app.add_option("-o,--output", a->output,
                 "The map to write (.ot, written crash-safely: an existing file is replaced only once the "
                 "new map is complete)")
      ->required()
      ->type_name("MAP.ot");
  addBuildOptions(app, a.get(), false);
  app.footer(
      "Progress goes to stderr (a bar on a terminal, a line every 10 % otherwise), the summary to stdout.\n"
      "Examples:\n"
      "  cndt map sequences/00 --frames 0:100 -o seq00.ot\n"
      "  cndt map kitti-raw/sequences/00 --cleaning --trajectory refined.txt -o clean.ot\n"
      "  cndt map sequences/07 --pose identity --mode ndt-om --eta 0.3 -o scan.ot\n"
      "  cndt map traversal2/ --update traversal1.ot -o lifelong.ot");
  return [a] { return runMap(*a); };
}

[[maybe_unused]] const bool registered = registerCommand(
    {"map", "Build a map from point-cloud logs (KITTI/SemanticKITTI, PCD, .graph, log2graph, x y z)", 10,
     &setupMap});

}  // namespace

// ---- step 4b: a map into which nothing went is wrong input ---------------------------

void checkNotEmpty(const MapArguments& a, const ClusteredNdtOcTree& tree, const Totals& t) {
  if (a.allow_empty || t.points_used > 0) return;
  const NdtSensorModel& m = tree.getSensorModel();
  std::string what;  // every input named: none gave a point
  for (const std::string& input : a.inputs) what += (what.empty() ? "" : ", ") + input;
  throw InputError(what, "no point was inserted: all " + std::to_string(t.points_read) + " points were " +
                             "NaN/Inf (" + std::to_string(t.points_nonfinite) + ") or out of range (" +
                             std::to_string(t.points_out_of_range) + " outside " + formatNumber(m.min_range_m) +
                             "-" + formatNumber(m.max_range_m) +
                             " m); nothing written (check the input's units and poses, set --min-range/"
                             "--max-range, or pass --allow-empty to write the empty map)");
}

// ---- the pipeline for other commands that build a map as `cndt map` does ----------

void addMapInputOption(CLI::App& app, MapArguments& a) { addInputOption(app, &a); }
void addMapBuildOptions(CLI::App& app, MapArguments& a, bool cleaning_default) {
  addBuildOptions(app, &a, cleaning_default);
}
double effectiveResolution(const MapArguments& a) {
  const bool given = a.resolution_option && a.resolution_option->count() > 0;
  return a.cleaning && !given ? 0.2 : a.resolution_m;
}
bool refinesPoses(const MapArguments& a) { return (a.cleaning || a.refine_poses) && !a.no_refine_poses; }
std::unique_ptr<registration::PoseRefiner> makePoseRefiner(const MapArguments& a, const ClusteredNdtOcTree& tree) {
  if (!refinesPoses(a)) return nullptr;
  return std::make_unique<registration::PoseRefiner>(registration::ScanMatchSettings::forMap(tree));
}
std::unique_ptr<ClusteredNdtOcTree> setUpMapTree(const MapArguments& a) { return setUpTree(a); }
std::vector<Input> openMapInputs(const MapArguments& a) { return openInputs(a); }
bool insertMapInputs(ClusteredNdtOcTree& tree, std::vector<Input>& inputs, Totals& totals, bool quiet,
                     registration::PoseRefiner* refiner) {
  return insertAll(tree, inputs, totals, quiet, refiner);
}

}  // namespace cndt::cli
