#pragma once
// The one list of each settings struct's fields, in the order the map file
// stores them: serialisation, reading and equality walk these lists, so a
// new field is added in one place (and changes the file format).

#include <tuple>
#include <vector>

#include "cndt_octomap/ClusteringSettings.h"
#include "cndt_octomap/SensorModel.h"

namespace cndt::detail {

/// A field of settings struct S; `what` names it in the reader's errors.
template <typename S, typename T>
struct SettingsField {
  T S::*member;
  const char* what;
};

template <typename S, typename T>
constexpr SettingsField<S, T> field(T S::*member, const char* what) {
  return {member, what};
}

inline constexpr auto kSensorModelFields = std::make_tuple(
    field(&NdtSensorModel::eta, "sensor model"), field(&NdtSensorModel::prob_hit, "sensor model"),
    field(&NdtSensorModel::prob_miss, "sensor model"), field(&NdtSensorModel::sensor_noise_m, "sensor model"),
    field(&NdtSensorModel::clamp_max_log_odds, "sensor model"),
    field(&NdtSensorModel::clamp_min_log_odds, "sensor model"),
    field(&NdtSensorModel::max_point_count, "sensor model"),
    field(&NdtSensorModel::min_points_for_gaussian, "sensor model"),
    field(&NdtSensorModel::eigenvalue_ratio, "sensor model"), field(&NdtSensorModel::min_range_m, "sensor model"),
    field(&NdtSensorModel::max_range_m, "sensor model"),
    field(&NdtSensorModel::decisive_likelihood, "sensor model"),
    field(&NdtSensorModel::min_pass_probability, "sensor model"),
    field(&NdtSensorModel::judge_new_cells_by_scan_gaussian, "sensor model flag"),
    field(&NdtSensorModel::decisive_needs_free_evidence, "sensor model flag"));

inline constexpr auto kClusteringFields = std::make_tuple(
    field(&ClusteringSettings::enabled, "clustering flag"),
    field(&ClusteringSettings::clusterable_classes, "clusterable classes"),
    field(&ClusteringSettings::instance_aware, "instance-aware flag"),
    field(&ClusteringSettings::w_own, "clustering settings"),
    field(&ClusteringSettings::w_cluster, "clustering settings"),
    field(&ClusteringSettings::membership_test, "membership test"),
    field(&ClusteringSettings::membership_prior, "clustering settings"),
    field(&ClusteringSettings::leave_threshold, "clustering settings"),
    field(&ClusteringSettings::evidence_decay, "clustering settings"),
    field(&ClusteringSettings::share_decisive_only, "update rule flag"),
    field(&ClusteringSettings::keep_ghosts, "update rule flag"),
    field(&ClusteringSettings::eject_new_occupant, "update rule flag"));

/// f(field) for every field of the list, in order.
template <typename Fields, typename F>
void forEachField(const Fields& fields, F&& f) {
  std::apply([&](const auto&... each) { (f(each), ...); }, fields);
}

/// Whether two settings agree in every field of the list.
template <typename S, typename Fields>
bool sameFields(const S& a, const S& b, const Fields& fields) {
  bool same = true;
  forEachField(fields, [&](const auto& f) { same = same && a.*(f.member) == b.*(f.member); });
  return same;
}

}  // namespace cndt::detail
