#include "ClassifyOptions.h"

#include <CLI/CLI.hpp>

namespace cndt::cli {

void ClassifyOptions::addTo(CLI::App& app) {
  app.add_option("--gaussian-gate", gate_,
                 "Keep a point only when its cell is occupied and, for a cell with a valid NDT Gaussian, its "
                 "Mahalanobis distance to that Gaussian (widened by --gate-noise) is below this (standard "
                 "deviations); 0: occupancy alone")
      ->check(CLI::Range(0.0, 1e6))
      ->type_name("SIGMA")
      ->capture_default_str();
  app.add_option("--gate-noise", noise_floor_m_,
                 "Noise floor of the Gaussian gate (m): the cell's covariance is widened by its square, so "
                 "that a point a few cm off a thin surface (sensor noise, residual pose error) still agrees")
      ->check(CLI::Range(0.0, 10.0))
      ->type_name("M")
      ->capture_default_str();
}

eval::ClassifySettings ClassifyOptions::settings(unsigned threads) const {
  eval::ClassifySettings s;
  s.max_mahalanobis = gate_;
  s.noise_floor_m = noise_floor_m_;
  s.threads = threads;
  return s;
}

}  // namespace cndt::cli
