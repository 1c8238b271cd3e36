// cndt sim --preset NAME -o DIR: a simulated urban scene with exact ground
// truth, written as SemanticKITTI sequences.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "Command.h"
#include "Console.h"
#include "Progress.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/sim/GroundTruth.h"
#include "cndt_octomap/sim/Scenario.h"

namespace cndt::cli {
namespace {

struct SimArguments {
  std::string preset = "lifelong";
  std::string out;
  uint64_t seed = 1;
  size_t scans = 0;
  bool rolling_shutter = false;
  bool quiet = false;
};

std::string presetList() {
  std::ostringstream s;
  const auto presets = sim::scenarioPresets();
  for (size_t i = 0; i < presets.size(); ++i) s << (i ? ", " : "") << presets[i];
  return s.str();
}

int runSim(const SimArguments& a) {
  sim::Scenario scenario;
  try {
    scenario = sim::makeScenario(a.preset, a.seed, a.scans);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  scenario.lidar.rolling_shutter = a.rolling_shutter;
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec) throw FileError(a.out, "cannot create the output folder (" + ec.message() + ")");
  size_t total = 0;
  for (const auto& t : scenario.traversals) total += t.scans;
  ScanProgress progress(total, ScanProgress::styleFor(a.quiet), "sim");
  const auto start = std::chrono::steady_clock::now();
  sim::writeScenario(scenario, a.out, [&](size_t done, size_t) { progress.update(done); });
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostream& out = std::cout;
  out << "preset " << a.preset << ", seed " << a.seed << ": " << total << " scans in "
      << formatDuration(seconds) << " (" << static_cast<long>(total / std::max(seconds, 1e-9))
      << " scans/s)\n";
  for (size_t t = 0; t < scenario.traversals.size(); ++t) {
    const std::string dir = sim::sequenceDirectory(a.out, scenario, t);
    const sim::GroundTruth truth = sim::groundTruth(scenario, t);
    size_t moving = 0, left = 0, arrived = 0;
    for (const auto& o : truth.objects) {
      moving += o.motion == sim::ObjectMotion::Moving;
      left += o.status == sim::ObjectStatus::Left;
      arrived += o.status == sim::ObjectStatus::Arrived;
    }
    out << "  " << dir << ": " << scenario.traversals[t].scans << " scans, " << truth.objects.size()
        << " objects (" << moving << " moving, " << left << " left, " << arrived << " arrived)\n";
  }
  return kExitOk;
}

CommandRunner setupSim(CLI::App& app) {
  auto a = std::make_shared<SimArguments>();
  app.add_option("--preset", a->preset, "Scene to simulate: " + presetList())
      ->capture_default_str()
      ->check(CLI::IsMember(sim::scenarioPresets()));
  app.add_option("-o,--output", a->out, "Output folder; sequences go to OUT/sequences/NN")
      ->required()
      ->type_name("DIR");
  app.add_option("--seed", a->seed, "Random seed: the same seed gives the same files, byte for byte")
      ->capture_default_str();
  app.add_option("--scans", a->scans,
                 "Scans per traversal (0: the preset's default); the route grows or shrinks to fit")
      ->capture_default_str();
  app.add_flag("--rolling-shutter", a->rolling_shutter,
               "Motion within the 0.1 s sweep, as a spinning LiDAR sees it: each column is fired "
               "from the sensor pose at its own time and left uncorrected, moving objects are "
               "re-placed 20 times per sweep (default off: every sweep is a snapshot)");
  app.add_flag("-q,--quiet", a->quiet, "No progress output");
  app.footer(
      "Writes velodyne/*.bin, labels/*.label (class | instance << 16), poses.txt, calib.txt and "
      "times.txt exactly as SemanticKITTI defines them, plus the ground truth: objects.csv (class, "
      "instance, motion, status static/moving/left/arrived, scans present, box size) and boxes.csv "
      "(each object's box per scan, world frame). All sequences of a preset share one world frame, "
      "so a map of 00 can be updated with 01. The LiDAR is modelled on a Velodyne HDL-64E: 64 beams "
      "from +2 to -24.8 deg, 2000 azimuth steps, 10 Hz, 120 m, range noise 0.02 m, 2% dropouts.");
  return [a] { return runSim(*a); };
}

[[maybe_unused]] const bool registered = registerCommand(
    {"sim", "Simulate a labelled urban scene with ground truth (SemanticKITTI layout)", 40, &setupSim});

}  // namespace
}  // namespace cndt::cli
