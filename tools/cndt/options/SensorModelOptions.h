#pragma once
// Command-line options of the NDT-OM sensor model (cndt::NdtSensorModel),
// reusable by every subcommand that builds or updates maps.
//
// Options are applied on top of a base model: NdtSensorModel::kitti() (the
// library defaults with the KITTI range limits) for a new map, the saved
// model for `--update`; `--paper` first replaces the base with
// NdtSensorModel::paper(). Only options given on the command line change
// the base, so an updated map keeps its saved settings unless overridden.

#include <functional>
#include <string>
#include <vector>

#include "cndt_octomap/SensorModel.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace cndt::cli {

class SensorModelOptions {
 public:
  /// Declares the options in an option group of `app`. The object must
  /// outlive parsing (CLI11 writes into it).
  /// `continues_maps`: the command has --update (its help says how it applies).
  void addTo(CLI::App& app, bool continues_maps = true);
  /// `base` (or paper() under --paper) with the given options applied;
  /// throws UsageError if the result is out of range.
  NdtSensorModel apply(const NdtSensorModel& base) const;
  /// Whether any of these options was given.
  bool anyGiven() const;

 private:
  struct Binding {
    CLI::Option* option;
    std::function<void(NdtSensorModel& into, const NdtSensorModel& from)> copy;
  };
  template <typename T>
  void bind(CLI::App& group, const std::string& name, T NdtSensorModel::*field, const std::string& help);

  NdtSensorModel values_ = NdtSensorModel::kitti();  // what the options parse into; their defaults
  bool paper_ = false;
  bool no_scan_gaussian_ = false;
  bool decisive_by_likelihood_ = false;
  std::vector<Binding> bindings_;
};

}  // namespace cndt::cli
