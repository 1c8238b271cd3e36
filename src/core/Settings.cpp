// Names and validation of the update modes and settings structs.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cndt_octomap/ClusteringSettings.h"
#include "cndt_octomap/SensorModel.h"
#include "cndt_octomap/UpdateMode.h"

namespace cndt {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

const char* toString(UpdateMode mode) {
  switch (mode) {
    case UpdateMode::OctoMap: return "octomap";
    case UpdateMode::NdtOm: return "ndt-om";
    case UpdateMode::ClusteredNdtOm: return "c-ndt-om";
  }
  return "unknown";
}

UpdateMode updateModeFromString(const std::string& name) {
  for (UpdateMode m : {UpdateMode::OctoMap, UpdateMode::NdtOm, UpdateMode::ClusteredNdtOm})
    if (name == toString(m)) return m;
  throw std::invalid_argument("unknown update mode '" + name +
                              "' (valid: octomap, ndt-om, c-ndt-om)");
}

const char* toString(MembershipTest test) {
  switch (test) {
    case MembershipTest::BetaBinomial: return "beta-binomial";
    case MembershipTest::PearsonPValue: return "pearson";
    case MembershipTest::ChiSquareDensity: return "chi2-density";
  }
  return "unknown";
}

MembershipTest membershipTestFromString(const std::string& name) {
  for (MembershipTest t : {MembershipTest::BetaBinomial, MembershipTest::PearsonPValue,
                           MembershipTest::ChiSquareDensity})
    if (name == toString(t)) return t;
  throw std::invalid_argument("unknown membership test '" + name +
                              "' (valid: beta-binomial, pearson, chi2-density)");
}

void NdtSensorModel::validate() const {
  require(std::isfinite(eta) && eta >= 0.0 && eta <= 0.5, "eta must be in [0, 0.5]");
  require(prob_hit > 0.5 && prob_hit < 1.0, "prob_hit must be in (0.5, 1)");
  require(prob_miss > 0.0 && prob_miss < 0.5, "prob_miss must be in (0, 0.5)");
  require(std::isfinite(sensor_noise_m) && sensor_noise_m > 0.0, "sensor_noise_m must be > 0");
  require(std::isfinite(clamp_max_log_odds) && clamp_max_log_odds > 0.0,
          "clamp_max_log_odds must be > 0");
  require(std::isfinite(clamp_min_log_odds) && clamp_min_log_odds < 0.0,
          "clamp_min_log_odds must be < 0");
  require(std::isfinite(max_point_count) && max_point_count >= 3.0, "max_point_count must be >= 3");
  require(min_points_for_gaussian >= 2, "min_points_for_gaussian must be >= 2");
  require(std::isfinite(eigenvalue_ratio) && eigenvalue_ratio >= 1.0, "eigenvalue_ratio must be >= 1");
  require(std::isfinite(min_range_m) && min_range_m >= 0.0, "min_range_m must be >= 0");
  require(max_range_m > min_range_m, "max_range_m must be > min_range_m");
  require(decisive_likelihood > 0.0 && decisive_likelihood < 1.0,
          "decisive_likelihood must be in (0, 1)");
  require(min_pass_probability > 0.0 && min_pass_probability < 0.5,
          "min_pass_probability must be in (0, 0.5)");
}

bool ClusteringSettings::isClusterable(uint16_t class_id) const {
  return std::find(clusterable_classes.begin(), clusterable_classes.end(), class_id) !=
         clusterable_classes.end();
}

void ClusteringSettings::validate() const {
  require(std::isfinite(w_own) && w_own >= 0.0, "w_own must be >= 0");
  require(std::isfinite(w_cluster) && w_cluster >= 0.0, "w_cluster must be >= 0");
  require(membership_prior > 0.0 && membership_prior < 1.0, "membership_prior must be in (0, 1)");
  require(leave_threshold >= 0.0 && leave_threshold < 1.0, "leave_threshold must be in [0, 1)");
  require(evidence_decay > 0.0 && evidence_decay <= 1.0, "evidence_decay must be in (0, 1]");
  require(clusterable_classes.size() <= 65536, "too many clusterable classes");
}

}  // namespace cndt
