#include "ScoringOptions.h"

#include <CLI/CLI.hpp>

#include "Console.h"

namespace cndt::cli {

void ScoringOptions::addTo(CLI::App& app) {
  CLI::App* g = app.add_option_group("Scoring", "The ground truth and the rules that score the final map");
  g->add_option("--score-min-range", min_range_m_,
                "Ground truth: points closer than this to their scan's sensor are not scored (m)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  g->add_option("--score-max-range", max_range_m_,
                "Ground truth: points farther than this from their scan's sensor are not scored (m; the "
                "DynamicMap Benchmark's 50; 0: no limit)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  g->add_option("--ignore-classes", ignored_classes_,
                "Ground truth: SemanticKITTI classes left out, comma-separated ids (default none: 0 unlabelled "
                "and 1 outlier count as static, as in the benchmark)")
      ->delimiter(',')
      ->type_name("ID,...");
  g->add_option("--mask", mask_,
                "Score only points whose per-point mask is 1: a folder of NNNNNN.bin (uint8 per point of "
                "velodyne/NNNNNN.bin); default: SEQUENCE/fov_mask when it exists")
      ->type_name("DIR");
  g->add_flag("--no-mask", no_mask_, "Score every point, even where SEQUENCE/fov_mask exists");
  g->add_option("--rules", rules_,
                "Which rules: cell (a point is kept when the map keeps it: its own cell is occupied), benchmark "
                "(the DynamicMap Benchmark's: kept when a kept point lies within --radius of it; holds every "
                "kept point in memory) or both")
      ->check(CLI::IsMember({"both", "cell", "benchmark"}))
      ->capture_default_str();
  g->add_option("--radius", radius_m_, "Benchmark rule: distance to the nearest kept point that keeps a point (m)")
      ->check(CLI::Range(1e-6, 100.0))
      ->capture_default_str();
  g->add_flag("--per-object", per_object_,
              "Also print the removal of each dynamic object (per instance id of a moving class)");
  classify_.addTo(*g);
}

eval::ScoringSettings ScoringOptions::settings() const {
  if (!mask_.empty() && no_mask_) throw UsageError("--mask and --no-mask exclude each other");
  if (max_range_m_ > 0.0 && min_range_m_ >= max_range_m_)
    throw UsageError("--score-min-range " + formatNumber(min_range_m_) + " must be below --score-max-range " +
                     formatNumber(max_range_m_));
  eval::ScoringSettings s;
  s.ground_truth.min_range_m = min_range_m_;
  s.ground_truth.max_range_m = max_range_m_;
  s.ground_truth.ignored_classes = ignored_classes_;
  s.benchmark_rule = rules_ != "cell";
  s.radius_m = radius_m_;
  s.classify = classify_.settings(1);
  if (no_mask_)
    s.mask = eval::ScoringSettings::Mask::Off;
  else if (!mask_.empty()) {
    s.mask = eval::ScoringSettings::Mask::Folder;
    s.mask_folder = mask_;
  }
  return s;
}

std::string ScoringOptions::describe(const eval::ScoringSettings& s) const {
  const auto& gt = s.ground_truth;
  std::string text = "Ground truth: every point ";
  if (gt.min_range_m > 0.0 && gt.max_range_m > 0.0)
    text += formatNumber(gt.min_range_m) + "-" + formatNumber(gt.max_range_m) + " m";
  else if (gt.max_range_m > 0.0)
    text += "within " + formatNumber(gt.max_range_m) + " m";
  else if (gt.min_range_m > 0.0)
    text += "beyond " + formatNumber(gt.min_range_m) + " m";
  else
    text += "at any range";
  text += " of its scan's sensor";
  if (s.mask != eval::ScoringSettings::Mask::Off) text += ", where its mask is 1 (when the input has one)";
  if (gt.ignored_classes.empty()) {
    text += ", every class";
  } else {
    text += ", classes ";
    for (size_t i = 0; i < gt.ignored_classes.size(); ++i)
      text += (i ? "," : "") + std::to_string(gt.ignored_classes[i]);
    text += " left out";
  }
  text += "; dynamic = classes 252-259, static = the rest. Cell rule: a point is kept when the map keeps it (its "
          "own cell occupied";
  if (s.classify.max_mahalanobis > 0.0)
    text += " and within " + formatNumber(s.classify.max_mahalanobis) + " sigma of the cell's Gaussian" +
            (s.classify.noise_floor_m > 0.0 ? " widened by " + formatNumber(100.0 * s.classify.noise_floor_m) + " cm"
                                            : std::string());
  text += ")";
  if (s.benchmark_rule)
    text += "; benchmark rule (DynamicMap Benchmark): kept when a point the map keeps lies within " +
            formatNumber(100.0 * s.radius_m) + " cm";
  return text + ". AA = sqrt(SA * DA).";
}

}  // namespace cndt::cli
