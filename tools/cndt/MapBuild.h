#pragma once
// The map-building pipeline of `cndt map`, for the commands that build a map
// exactly as it does (`cndt clean`): its options, the tree set-up, the
// inputs, the insertion of every chosen scan with progress. The code lives
// in commands/MapCommand.cpp; this header only lets others call it.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/io/Scan.h"
#include "cndt_octomap/registration/PoseRefiner.h"
#include "options/ClusteringOptions.h"
#include "options/FrameRange.h"
#include "options/SensorModelOptions.h"
#include "options/ThreadOptions.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace cndt::cli {

/// What `cndt map`'s options parse into.
struct MapArguments {
  std::vector<std::string> inputs;
  std::string output;
  std::string update;
  std::string mode = toString(UpdateMode::ClusteredNdtOm);
  double resolution_m = 0.6;
  std::string pose = "source";
  bool no_labels = false;
  bool partial_sequence = false;  // a KITTI velodyne/ holding the first scans of a longer sequence
  bool allow_empty = false;       // write a map into which no point went
  bool quiet = false;
  /// The settings recommended for cleaning (0.2 m unless -r is given,
  /// NdtSensorModel::cleaning(), pose refinement); `cndt clean`'s default.
  bool cleaning = false;
  bool refine_poses = false;
  bool no_refine_poses = false;
  std::string trajectory;  // TUM file of the poses the scans were inserted with
  CLI::Option* mode_option = nullptr;
  CLI::Option* resolution_option = nullptr;
  SensorModelOptions sensor;
  ClusteringOptions clustering;
  ThreadOptions threads;
  FrameRangeOption frames;
};

/// One INPUT opened, with the scans chosen by --frames.
struct Input {
  std::string path;
  std::unique_ptr<io::ScanSource> source;
  std::vector<size_t> positions;  // the scans to insert
  // What reading found, for the warnings at the end.
  size_t nonfinite_points = 0;
  size_t scans_with_nonfinite = 0;
  std::string first_nonfinite_file;
};

/// What the insertion did, for the summary.
struct Totals {
  size_t scans_inserted = 0;
  size_t scans_empty = 0;  // no finite point left: skipped
  size_t points_read = 0;
  size_t points_used = 0;
  size_t points_out_of_range = 0;  // also outside the key space
  size_t points_nonfinite = 0;
  double update_s = 0.0;
  /// With pose refinement: the correction of every inserted scan, in order.
  std::vector<Eigen::Isometry3d> corrections;
  size_t scans_refined = 0, scans_rejected = 0;
  double refine_s = 0.0;
  /// The pose each inserted scan went in with, and its frame index.
  std::vector<Eigen::Isometry3d> poses;
  std::vector<size_t> frames;
};

/// INPUT... (positional), as `cndt map` declares it.
void addMapInputOption(CLI::App& app, MapArguments& a);
/// Every option of `cndt map` but INPUT and -o: mode, resolution, frames,
/// pose, labels, --update, threads, quiet, pose refinement, sensor model,
/// clustering. With `cleaning_default` the cleaning settings are the default
/// (a.cleaning is set) and --map-defaults takes `cndt map`'s instead.
void addMapBuildOptions(CLI::App& app, MapArguments& a, bool cleaning_default = false);

/// The resolution the arguments ask for (--cleaning's 0.2 m unless -r).
double effectiveResolution(const MapArguments& a);
/// Whether scans are registered against the map before insertion.
bool refinesPoses(const MapArguments& a);
/// The refiner for `tree` when the arguments ask for one, else null.
std::unique_ptr<registration::PoseRefiner> makePoseRefiner(const MapArguments& a, const ClusteredNdtOcTree& tree);

/// The tree to insert into: new, or read from --update; throws UsageError
/// or the library's errors.
std::unique_ptr<ClusteredNdtOcTree> setUpMapTree(const MapArguments& a);
/// Every INPUT opened and checked, with its chosen scans; throws InputError.
std::vector<Input> openMapInputs(const MapArguments& a);
/// Throws InputError when no point went into the map (every point NaN/Inf
/// or out of range, or every scan empty), unless --allow-empty was given:
/// an empty map is almost always wrong input.
void checkNotEmpty(const MapArguments& a, const ClusteredNdtOcTree& tree, const Totals& totals);
/// Inserts the chosen scans of every input in order (each registered by
/// `refiner` first, when given), with progress on stderr and a warning per
/// input with NaN/Inf points; false (after printing why) when a signal
/// (Interrupt.h) came before the last scan was inserted or during it.
bool insertMapInputs(ClusteredNdtOcTree& tree, std::vector<Input>& inputs, Totals& totals, bool quiet,
                     registration::PoseRefiner* refiner = nullptr);

}  // namespace cndt::cli
