#include "ClassifyOptions.h"

#include <CLI/CLI.hpp>

namespace cndt::cli {

void ClassifyOptions::addTo(CLI::App& app) {
  app.add_option("--gaussian-gate", gate_,
                 "Keep a point only when its cell is occupied and, for a cell with a valid NDT Gaussian, its "
                 "Mahalanobis distance to that Gaussian is below this (standard deviations); 0: occupancy alone")
      ->check(CLI::Range(0.0, 1e6))
      ->type_name("SIGMA")
      ->capture_default_str();
}

eval::ClassifySettings ClassifyOptions::settings(unsigned threads) const {
  eval::ClassifySettings s;
  s.max_mahalanobis = gate_;
  s.threads = threads;
  return s;
}

}  // namespace cndt::cli
