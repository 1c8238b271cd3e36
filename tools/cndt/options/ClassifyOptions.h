#pragma once
// --gaussian-gate: the keep/remove decision of each point by the final map
// (cndt::eval::ClassifySettings), shared by `cndt clean` and `cndt eval`.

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
  double gate_ = 0.0;
};

}  // namespace cndt::cli
