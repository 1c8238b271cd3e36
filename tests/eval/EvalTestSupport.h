#pragma once
// Hand-made maps with known answers for the evaluation tests: one labelled
// OctoMap-mode scan puts a hit (and its label) in exactly the cells asked
// for, from a sensor high above them.

#include <octomap/Pointcloud.h>

#include <cstdint>
#include <vector>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt::test {

struct LabelledCell {
  octomap::point3d centre;  ///< any point inside the cell
  uint32_t label;           ///< SemanticKITTI encoding
};

inline const octomap::point3d kSkySensor(0.0f, 0.0f, 30.0f);

/// Inserts one labelled scan, one point per cell, into `map` (OctoMap mode
/// for the scan: a hit makes a cell occupied at once; the map's own mode is
/// restored).
inline void addCells(ClusteredNdtOcTree& map, const std::vector<LabelledCell>& cells,
                     const octomap::point3d& origin = kSkySensor) {
  const UpdateMode mode = map.getUpdateMode();
  map.setUpdateMode(UpdateMode::OctoMap);
  octomap::Pointcloud points;
  std::vector<uint32_t> labels;
  for (const auto& c : cells) {
    points.push_back(c.centre);
    labels.push_back(c.label);
  }
  map.insertPointCloud(points, labels, origin);
  map.setUpdateMode(mode);
}

/// The centre of the cell holding p.
inline octomap::point3d cellCentre(const ClusteredNdtOcTree& map, const octomap::point3d& p) {
  return map.keyToCoord(map.coordToKey(p));
}

/// Makes the cell holding p free (log-odds -2), keeping its payload: what a
/// lifelong update does to a vacated cell, reduced to its effect on occupancy.
inline void freeCell(ClusteredNdtOcTree& map, const octomap::point3d& p) {
  map.setNodeValue(p, -2.0f);
}

}  // namespace cndt::test
