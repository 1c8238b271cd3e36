#pragma once
// How `cndt eval dynamic` scores a map: the ground truth (range from each
// scan's sensor, classes, the per-point mask), the rules, the keep/remove
// decision. Defaults are the DynamicMap Benchmark's: points within 50 m,
// every class (dynamic: 252-259), the mask beside velodyne/ when there is one.

#include <cstdint>
#include <string>
#include <vector>

#include "ClassifyOptions.h"
#include "cndt_octomap/eval/Experiments.h"

namespace CLI {
class App;
}

namespace cndt::cli {

class ScoringOptions {
 public:
  void addTo(CLI::App& app);
  /// The scoring settings given; throws UsageError for a bad combination.
  eval::ScoringSettings settings() const;
  /// Whether to print one row per dynamic object.
  bool perObject() const { return per_object_; }
  /// One line that says what the ground truth is and which rules score it.
  std::string describe(const eval::ScoringSettings& s) const;

 private:
  double min_range_m_ = 0.0;
  double max_range_m_ = 50.0;
  std::vector<uint16_t> ignored_classes_;
  std::string mask_;
  bool no_mask_ = false;
  std::string rules_ = "both";
  double radius_m_ = 0.05;
  bool per_object_ = false;
  ClassifyOptions classify_;
};

}  // namespace cndt::cli
