#include "cndt_octomap/eval/MapVariant.h"

#include <stdexcept>

namespace cndt::eval {
namespace {

std::vector<std::string> splitSpec(const std::string& spec) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (;;) {
    const size_t plus = spec.find('+', start);
    parts.push_back(spec.substr(start, plus == std::string::npos ? std::string::npos : plus - start));
    if (plus == std::string::npos) break;
    start = plus + 1;
  }
  return parts;
}

double numberIn(const std::string& spec, const std::string& part, const std::string& text) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument("map variant '" + spec + "': '" + part + "' needs a number after '='");
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

std::vector<std::string> mapVariantModifiers() {
  return {"beta-binomial", "pearson",        "chi2-density", "share-all", "no-ghosts",
          "keep-new-occupants", "instance-aware", "class-only", "no-clustering", "paper", "cleaning",
          "refine", "no-refine", "eta=X", "clamp-min=X", "p-miss=X", "evidence-decay=X", "prior=X"};
}

MapVariant parseMapVariant(const std::string& spec, const MapVariant& base) {
  MapVariant v = base;
  v.name = spec;
  const std::vector<std::string> parts = splitSpec(spec);
  try {
    v.mode = updateModeFromString(parts.front());
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("map variant '" + spec + "': '" + parts.front() +
                                "' is not a mode (octomap, ndt-om, c-ndt-om)");
  }
  for (size_t i = 1; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const size_t eq = part.find('=');
    if (eq != std::string::npos) {
      const std::string key = part.substr(0, eq);
      const double value = numberIn(spec, part, part.substr(eq + 1));
      if (key == "eta")
        v.sensor_model.eta = value;
      else if (key == "clamp-min")
        v.sensor_model.clamp_min_log_odds = value;
      else if (key == "p-miss")
        v.sensor_model.prob_miss = value;
      else if (key == "evidence-decay")
        v.clustering.evidence_decay = value;
      else if (key == "prior")
        v.clustering.membership_prior = value;
      else
        throw std::invalid_argument("map variant '" + spec + "': unknown setting '" + key +
                                    "' (valid: " + joined(mapVariantModifiers()) + ")");
      continue;
    }
    if (part == "beta-binomial" || part == "pearson" || part == "chi2-density")
      v.clustering.membership_test = membershipTestFromString(part);
    else if (part == "share-all")
      v.clustering.share_decisive_only = false;
    else if (part == "no-ghosts")
      v.clustering.keep_ghosts = false;
    else if (part == "keep-new-occupants")
      v.clustering.eject_new_occupant = false;
    else if (part == "instance-aware")
      v.clustering.instance_aware = true;
    else if (part == "class-only")
      v.clustering.instance_aware = false;
    else if (part == "no-clustering")
      v.clustering.enabled = false;
    else if (part == "paper") {
      const NdtSensorModel paper = NdtSensorModel::paper();
      v.sensor_model.clamp_min_log_odds = paper.clamp_min_log_odds;
      v.sensor_model.clamp_max_log_odds = paper.clamp_max_log_odds;
      v.sensor_model.decisive_needs_free_evidence = paper.decisive_needs_free_evidence;
    } else if (part == "cleaning") {
      const NdtSensorModel cleaning = NdtSensorModel::cleaning();
      v.sensor_model.prob_miss = cleaning.prob_miss;
      v.sensor_model.clamp_min_log_odds = cleaning.clamp_min_log_odds;
      v.refine_poses = true;
    } else if (part == "refine")
      v.refine_poses = true;
    else if (part == "no-refine")
      v.refine_poses = false;
    else
      throw std::invalid_argument("map variant '" + spec + "': unknown modifier '" + part +
                                  "' (valid: " + joined(mapVariantModifiers()) + ")");
  }
  try {
    v.sensor_model.validate();
    v.clustering.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("map variant '" + spec + "': " + e.what());
  }
  return v;
}

}  // namespace cndt::eval
