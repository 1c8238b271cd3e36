#pragma once
// --gaussian-gate and --gate-noise: the keep/remove decision of each point by
// the final map (cndt::eval::ClassifySettings), shared by `cndt clean` and
// `cndt eval`. The defaults are ClassifySettings::recommended().

#include "cndt_octomap/eval/PointClassification.h"

namespace CLI {
class App;
}

namespace cndt::cli {

class ClassifyOptions {
 public:
  void addTo(CLI::App& app);
  /// The settings given, with `threads`.
  eval::ClassifySettings settings(unsigned threads) const;

 private:
  double gate_ = eval::ClassifySettings::recommended().max_mahalanobis;
  double noise_floor_m_ = eval::ClassifySettings::recommended().noise_floor_m;
};

}  // namespace cndt::cli
