#pragma once
// The settings of a map in words, for `cndt info` and the `cndt map` summary.

#include <string>

#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::cli {

/// "eta 0.2, p_hit 0.6, ..." on one line.
std::string describeSensorModel(const NdtSensorModel& model);
/// "on; classes car, bicycle, ...; ..." on one line.
std::string describeClustering(const ClusteringSettings& settings);
/// OctoMap's own parameters of the tree (used in octomap mode and by
/// isNodeOccupied in every mode).
std::string describeOctoMapModel(const ClusteredNdtOcTree& tree);
/// "car", or "class-300" for an id SemanticKITTI does not define.
std::string className(uint16_t class_id);

}  // namespace cndt::cli
