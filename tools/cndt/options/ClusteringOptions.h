#pragma once
// Command-line options of the C-NDT-OM clustering (cndt::ClusteringSettings),
// applied on top of a base as SensorModelOptions are: the defaults for a new
// map, the saved settings for `--update`.

#include <functional>
#include <string>
#include <vector>

#include "cndt_octomap/ClusteringSettings.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace cndt::cli {

class ClusteringOptions {
 public:
  /// `continues_maps`: the command has --update (its help says how it applies).
  void addTo(CLI::App& app, bool continues_maps = true);
  /// Throws UsageError for an unknown class name or a value out of range.
  ClusteringSettings apply(const ClusteringSettings& base) const;
  bool anyGiven() const;

 private:
  struct Binding {
    CLI::Option* option;
    std::function<void(ClusteringSettings& into, const ClusteringSettings& from)> copy;
  };
  template <typename T>
  void bind(CLI::App& group, const std::string& name, T ClusteringSettings::*field, const std::string& help);

  ClusteringSettings values_;
  bool no_clustering_ = false;
  bool instance_aware_ = false;
  bool share_all_ = false;
  bool no_ghosts_ = false;
  bool keep_new_occupants_ = false;
  std::string membership_test_;
  std::vector<std::string> classes_;
  std::vector<CLI::Option*> flags_;
  CLI::Option* membership_test_option_ = nullptr;
  CLI::Option* classes_option_ = nullptr;
  std::vector<Binding> bindings_;
};

}  // namespace cndt::cli
