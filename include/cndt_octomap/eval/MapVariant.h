#pragma once
// One configuration of the map to evaluate: an update mode with its sensor
// model and clustering settings, named by a short spec so that one
// evaluation can compare several (the modes, eta values, membership tests,
// each update rule switched off):
//
//   MODE[+MODIFIER]...      e.g. "c-ndt-om", "ndt-om+eta=0.5",
//                           "c-ndt-om+pearson", "c-ndt-om+no-ghosts+eta=0.5"
//   MODE                    octomap | ndt-om | c-ndt-om
//   membership test         beta-binomial | pearson | chi2-density
//   update rules off        share-all (rule 1) | no-ghosts (rule 2) |
//                           keep-new-occupants (rule 3)
//   clustering              instance-aware | class-only | no-clustering
//   sensor model            paper (the reference's clamp -255 and decisive
//                           test h > p_th; other values kept) | cleaning
//                           (NdtSensorModel::cleaning()'s p_miss and clamp,
//                           with pose refinement)
//   poses                   refine | no-refine (register each scan against
//                           the map before inserting it)
//   numbers                 eta=X | clamp-min=X | p-miss=X | evidence-decay=X |
//                           prior=X
//
// Modifiers apply on top of a base (the defaults, or what the command line
// set), left to right.

#include <string>
#include <vector>

#include "cndt_octomap/ClusteringSettings.h"
#include "cndt_octomap/SensorModel.h"
#include "cndt_octomap/UpdateMode.h"

namespace cndt::eval {

struct MapVariant {
  std::string name;  ///< the spec it was parsed from
  UpdateMode mode = UpdateMode::ClusteredNdtOm;
  /// The evaluation starts from the paper's KITTI range limits, as `cndt map` does.
  NdtSensorModel sensor_model = NdtSensorModel::kitti();
  ClusteringSettings clustering;
  /// Register each scan against the map before inserting it
  /// (registration::PoseRefiner).
  bool refine_poses = false;
};

/// Parses a spec on top of `base` (whose name and mode the spec replaces).
/// Throws std::invalid_argument naming the bad part and the valid ones, or
/// the parameter out of range.
MapVariant parseMapVariant(const std::string& spec, const MapVariant& base = {});

/// The modifiers parseMapVariant understands (for help texts).
std::vector<std::string> mapVariantModifiers();

}  // namespace cndt::eval
