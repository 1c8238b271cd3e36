// cndt convert SEQUENCE -o DIR: a labelled sequence (SemanticKITTI layout,
// e.g. kitti-raw-0005) written in the DynamicMap Benchmark's layout, so that
// its methods and this project run on the same input and are scored by the
// same code (`cndt eval benchmark`).

#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>

#include "Command.h"
#include "Console.h"
#include "Interrupt.h"
#include "OutputPath.h"
#include "Progress.h"
#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/eval/DynamicMapExport.h"
#include "cndt_octomap/io/PointMask.h"
#include "cndt_octomap/io/Scan.h"
#include "options/FrameRange.h"

namespace cndt::cli {
namespace {

struct ConvertArguments {
  std::string input;
  std::string out;
  std::string pose = "source";
  std::string mask;
  bool no_mask = false;
  bool crop_to_mask = false;
  double scan_max_range_m = 0.0;
  double gt_max_range_m = 50.0;
  bool no_labels = false;
  bool quiet = false;
  FrameRangeOption frames;
};

int runConvert(const ConvertArguments& a) {
  if (!a.mask.empty() && a.no_mask) throw UsageError("--mask and --no-mask exclude each other");
  checkOutputFolder(a.out);
  io::SourceOptions options;
  options.pose = a.pose == "identity" ? io::SourceOptions::Pose::Identity : io::SourceOptions::Pose::FromSource;
  options.mask_folder = a.no_mask ? "" : (a.mask.empty() ? io::findDefaultMaskFolder(a.input) : a.mask);
  if (a.crop_to_mask && options.mask_folder.empty())
    throw UsageError("--crop-to-mask: " + a.input + " has no mask folder (" + io::kDefaultMaskFolder +
                     "/ beside velodyne/); name one with --mask");
  const auto source = io::openScanSource(a.input, options);
  if (!source->hasLabels())
    throw InputError(a.input, "has no labels: gt_cloud.pcd needs SemanticKITTI labels (labels/*.label)");
  std::vector<size_t> positions;
  try {
    positions = a.frames.select(source->size());
  } catch (const std::out_of_range& e) {
    throw InputError(a.input, e.what());
  }

  eval::DynamicMapExportSettings settings;
  settings.ground_truth.max_range_m = a.gt_max_range_m;
  settings.crop_to_mask = a.crop_to_mask;
  settings.scan_max_range_m = a.scan_max_range_m;
  settings.labels = !a.no_labels;
  if (!a.quiet)
    std::cerr << "cndt convert: " << source->describe() << ", writing " << positions.size() << " scans\n";
  eval::DynamicMapExporter exporter(a.out, settings);
  installInterruptHandler();
  const auto start = std::chrono::steady_clock::now();
  ScanProgress progress(positions.size(), ScanProgress::styleFor(a.quiet), "convert");
  size_t done = 0, skipped_nonfinite = 0;
  for (size_t position : positions) {
    if (interruptRequested()) {
      progress.finish();
      reportInterrupted("after " + std::to_string(done) + " scans",
                        a.out + "/pcd holds the scans written so far, gt_cloud.pcd was not written");
      return kExitInterrupted;
    }
    const io::Scan scan = source->read(position);
    skipped_nonfinite += scan.skipped_nonfinite;
    exporter.addScan(scan.points, scan.labels, scan.mask, scan.T_world_sensor);
    progress.update(++done);
  }
  progress.finish();
  exporter.finish();
  // The names of the instances travel with the ground truth (eval reads them).
  const std::filesystem::path tracks = std::filesystem::path(a.input) / "tracks.csv";
  std::error_code ec;
  if (std::filesystem::is_regular_file(tracks, ec)) {
    const std::string text = [&] {
      std::ifstream in(tracks, std::ios::binary);
      return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }();
    writeFileAtomically((std::filesystem::path(a.out) / "tracks.csv").string(), [&](std::ostream& os) { os << text; });
  }
  if (skipped_nonfinite > 0)
    printWarning(a.input + ": skipped " + std::to_string(skipped_nonfinite) + " NaN/Inf points");
  const auto& gt = exporter.groundTruth();
  size_t dynamic = 0;
  for (uint8_t d : gt.dynamic) dynamic += d;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << a.out << "/pcd: " << exporter.scans() << " scans, " << exporter.pointsWritten() << " points"
            << (a.crop_to_mask ? " (inside the mask" : " (whole scans")
            << (a.scan_max_range_m > 0.0 ? ", within " + formatNumber(a.scan_max_range_m) + " m)" : ")") << "\n"
            << a.out << "/gt_cloud.pcd: " << gt.size() << " points (" << dynamic << " dynamic), within "
            << formatNumber(a.gt_max_range_m) << " m of their scan's sensor"
            << (options.mask_folder.empty() ? "" : ", inside the masks of " + options.mask_folder) << "\n"
            << "time:     " << formatDuration(seconds) << "\n";
  return kExitOk;
}

CommandRunner setupConvert(CLI::App& app) {
  auto a = std::make_shared<ConvertArguments>();
  app.add_option("SEQUENCE", a->input,
                 "A labelled sequence: a SemanticKITTI sequence folder (velodyne/, labels/, poses.txt, calib.txt, "
                 "optional fov_mask/), or anything `cndt map` reads with labels")
      ->required()
      ->type_name("PATH");
  app.add_option("-o,--output", a->out, "Output folder: DIR/pcd/NNNNNN.pcd and DIR/gt_cloud.pcd")
      ->required()
      ->type_name("DIR");
  a->frames.addTo(app);
  app.add_option("--pose", a->pose, "Where scan poses come from: source or identity (as for `cndt map`)")
      ->check(CLI::IsMember({"source", "identity"}))
      ->capture_default_str();
  app.add_option("--mask", a->mask,
                 "Per-point masks (NNNNNN.bin, uint8 per point): the ground truth holds only points whose mask is "
                 "1; default: SEQUENCE/fov_mask when it exists")
      ->type_name("DIR");
  app.add_flag("--no-mask", a->no_mask, "Ignore SEQUENCE/fov_mask: every point is ground truth");
  app.add_flag("--crop-to-mask", a->crop_to_mask,
               "Also crop the scans to the mask (the benchmark's camera-view form); default: whole scans");
  app.add_option("--scan-max-range", a->scan_max_range_m,
                 "Crop the scans to points within this of their sensor (m); 0: no limit")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app.add_option("--gt-max-range", a->gt_max_range_m,
                 "gt_cloud.pcd holds the points within this of their scan's sensor (m; the benchmark's 50; 0: all)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app.add_flag("--no-labels", a->no_labels, "Write the scans without their label field (x y z only)");
  app.add_flag("-q,--quiet", a->quiet, "No progress output");
  app.footer(
      "World point = LiDAR pose * sensor point (LiDAR pose = inverse(Tr) * P * Tr for KITTI). gt_cloud.pcd: x y z "
      "intensity label, intensity 1 for the moving classes 252-259, 0 for every other class (0 unlabelled "
      "included). Scans: x y z [label], VIEWPOINT = the sensor pose. Examples:\n"
      "  cndt convert kitti-raw-0005/sequences/00 -o raw-full                       # whole scans, gt in the camera view\n"
      "  cndt convert kitti-raw-0005/sequences/00 -o raw-cam --crop-to-mask --scan-max-range 50   # the benchmark's form");
  return [a] { return runConvert(*a); };
}

[[maybe_unused]] const bool registered = registerCommand(
    {"convert", "Write a labelled sequence in the DynamicMap Benchmark's layout (pcd/, gt_cloud.pcd)", 45,
     &setupConvert});

}  // namespace
}  // namespace cndt::cli
