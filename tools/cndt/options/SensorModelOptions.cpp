#include "SensorModelOptions.h"

#include <CLI/CLI.hpp>

#include <cstring>
#include <utility>

#include "Console.h"

namespace cndt::cli {
namespace {

// The library names its fields; the user typed options.
std::string withOptionNames(std::string message) {
  static const std::pair<const char*, const char*> names[] = {
      {"max_range_m", "--max-range"}, {"min_range_m", "--min-range"}, {"prob_hit", "--prob-hit"},
      {"prob_miss", "--prob-miss"}, {"sensor_noise_m", "--sensor-noise"}, {"clamp_max_log_odds", "--clamp-max"},
      {"clamp_min_log_odds", "--clamp-min"}, {"max_point_count", "--max-point-count"},
      {"min_points_for_gaussian", "--min-gaussian-points"}, {"eigenvalue_ratio", "--eigenvalue-ratio"},
      {"decisive_likelihood", "--decisive-likelihood"}, {"min_pass_probability", "--min-pass-probability"},
      {"eta", "--eta"}};
  for (const auto& [field, option] : names) {
    const size_t at = message.find(field);
    if (at != std::string::npos) message.replace(at, std::strlen(field), option);
  }
  return message;
}

}  // namespace

template <typename T>
void SensorModelOptions::bind(CLI::App& group, const std::string& name, T NdtSensorModel::*field,
                              const std::string& help) {
  CLI::Option* option = group.add_option(name, values_.*field, help)->capture_default_str();
  bindings_.push_back({option, [field](NdtSensorModel& into, const NdtSensorModel& from) {
                         into.*field = from.*field;
                       }});
}

void SensorModelOptions::addTo(CLI::App& app, bool continues_maps) {
  CLI::App& g = *app.add_option_group(
      "Sensor model (ndt-om, c-ndt-om; the ranges apply in every mode)",
      std::string("NDT-OM's per-scan evidence.") +
          (continues_maps ? " With --update the map's saved values are kept unless given here." : ""));
  g.add_flag("--paper", paper_,
                             "Start from the reference's experiment settings (symmetric log-odds clamp "
                             "+-255) instead of this command's defaults; options below still override");
  bind(g, "--eta", &NdtSensorModel::eta,
       "Strength of the free evidence of a ray through a Gaussian, in [0, 0.5]: p = 0.5 - eta*h*(1-e)");
  bind(g, "--prob-hit", &NdtSensorModel::prob_hit,
       "Per-point probability that the endpoint cell is occupied, in (0.5, 1)");
  bind(g, "--prob-miss", &NdtSensorModel::prob_miss,
       "Per-point probability for a traversed cell without a valid Gaussian, in (0, 0.5)");
  bind(g, "--sensor-noise", &NdtSensorModel::sensor_noise_m,
       "Range noise of the sensor (m); s = noise + 0.5 * range / 30");
  bind(g, "--clamp-min", &NdtSensorModel::clamp_min_log_odds,
       "Free-side log-odds clamp (< 0). Near 0 lets cells seen free turn occupied again within a few scans "
       "(arrivals); -255 (--paper) keeps them free almost for ever");
  bind(g, "--clamp-max", &NdtSensorModel::clamp_max_log_odds, "Occupied-side log-odds clamp (> 0)");
  bind(g, "--max-point-count", &NdtSensorModel::max_point_count,
       "Cap on a cell's point count N (points); past it old moments are down-weighted");
  bind(g, "--min-gaussian-points", &NdtSensorModel::min_points_for_gaussian,
       "Points a cell needs before the ray model uses its Gaussian (>= 2)");
  bind(g, "--eigenvalue-ratio", &NdtSensorModel::eigenvalue_ratio,
       "Covariance eigenvalues are raised to at least lambda_max / this (>= 1)");
  bind(g, "--min-range", &NdtSensorModel::min_range_m,
       "Points closer to the sensor are dropped (m). The defaults of both ranges are the paper's KITTI "
       "setting (NdtSensorModel::kitti()); the library's own drop no point");
  bind(g, "--max-range", &NdtSensorModel::max_range_m,
       "Points farther from the sensor are dropped (m); in octomap mode their rays still clear free space "
       "up to this range, as OctoMap's maxrange does");
  bind(g, "--decisive-likelihood", &NdtSensorModel::decisive_likelihood,
       "p_th: a pass through a Gaussian is decisive (shared with the cluster, counted as a miss for "
       "membership) when h * (1 - e), or h under --decisive-by-likelihood, exceeds this; in (0, 1)");
  bind(g, "--min-pass-probability", &NdtSensorModel::min_pass_probability,
       "Lower bound on the per-point probability p of a pass, in (0, 0.5)");
  g.add_flag("--decisive-by-likelihood", decisive_by_likelihood_,
             "The paper's decisive test h > p_th (as --paper does), instead of h * (1 - e) > p_th, which keeps "
             "passes that graze a Gaussian just before their own endpoint from counting as misses (default: "
             "h * (1 - e))");
  g.add_flag("--no-scan-gaussian", no_scan_gaussian_,
                 "Judge a traversed cell that has no Gaussian in the map yet by p_miss, not by the scan's own "
                 "Gaussian of it (default: by the scan's Gaussian)");
}

NdtSensorModel SensorModelOptions::apply(const NdtSensorModel& base) const {
  NdtSensorModel model = paper_ ? NdtSensorModel::paper() : base;
  for (const Binding& b : bindings_)
    if (b.option->count() > 0) b.copy(model, values_);
  if (no_scan_gaussian_) model.judge_new_cells_by_scan_gaussian = false;
  if (decisive_by_likelihood_) model.decisive_needs_free_evidence = false;
  try {
    model.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("invalid sensor model: ") + withOptionNames(e.what()));
  }
  return model;
}

bool SensorModelOptions::anyGiven() const {
  if (paper_ || no_scan_gaussian_ || decisive_by_likelihood_) return true;
  for (const Binding& b : bindings_)
    if (b.option->count() > 0) return true;
  return false;
}

}  // namespace cndt::cli
