#include "SettingsText.h"

#include "Console.h"
#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt::cli {
namespace {

const char* yesNo(bool v) { return v ? "yes" : "no"; }

}  // namespace

std::string className(uint16_t class_id) {
  const SemanticLabel* label = findSemanticLabel(class_id);
  return label ? std::string(label->name) : "class-" + std::to_string(class_id);
}

std::string describeSensorModel(const NdtSensorModel& m) {
  const auto n = formatNumber;
  return "eta " + n(m.eta) + ", p_hit " + n(m.prob_hit) + ", p_miss " + n(m.prob_miss) + ", sensor noise " +
         n(m.sensor_noise_m) + " m, log-odds clamp [" + n(m.clamp_min_log_odds) + ", " +
         n(m.clamp_max_log_odds) + "], range " + n(m.min_range_m) + "-" + n(m.max_range_m) +
         " m, point cap " + n(m.max_point_count) + ", Gaussian from " + std::to_string(m.min_points_for_gaussian) +
         " points, eigenvalue ratio " + n(m.eigenvalue_ratio) + ", decisive likelihood " +
         n(m.decisive_likelihood) + (m.decisive_needs_free_evidence ? " (test h*(1-e) > p_th)" : " (test h > p_th)") +
         ", min pass probability " + n(m.min_pass_probability) +
         ", new cells judged by the scan's Gaussian: " + yesNo(m.judge_new_cells_by_scan_gaussian);
}

std::string describeClustering(const ClusteringSettings& c) {
  if (!c.enabled) return "off";
  std::string classes;
  for (uint16_t id : c.clusterable_classes) {
    const SemanticLabel* label = findSemanticLabel(id);
    classes += (classes.empty() ? "" : ",") + (label ? std::string(label->name) : std::to_string(id));
  }
  const auto n = formatNumber;
  return std::string("on, classes ") + (classes.empty() ? "(none)" : classes) + ", instance-aware " +
         yesNo(c.instance_aware) + ", w_own " + n(c.w_own) + ", w_cluster " + n(c.w_cluster) +
         ", membership test " + toString(c.membership_test) + " (prior " + n(c.membership_prior) +
         "), leave below " + n(c.leave_threshold) + ", evidence decay " + n(c.evidence_decay) +
         ", decisive evidence only " + yesNo(c.share_decisive_only) + ", ghosts " + yesNo(c.keep_ghosts) +
         ", eject new occupants " + yesNo(c.eject_new_occupant);
}

std::string describeOctoMapModel(const ClusteredNdtOcTree& tree) {
  const auto n = formatNumber;
  return "p_hit " + n(tree.getProbHit()) + ", p_miss " + n(tree.getProbMiss()) + ", clamp [" +
         n(tree.getClampingThresMin()) + ", " + n(tree.getClampingThresMax()) + "], occupancy threshold " +
         n(tree.getOccupancyThres());
}

}  // namespace cndt::cli
