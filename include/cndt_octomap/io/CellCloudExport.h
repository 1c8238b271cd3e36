#pragma once
// The occupied cells of a map as a point cloud, one point per occupied leaf,
// for tools that read PCD or PLY (CloudCompare, PCL, Open3D, benchmarks).
//
// Each point: x y z (float32; the NDT mean of the cell's points, or the leaf
// centre when the cell holds no points, e.g. pruned leaves), label (uint32,
// SemanticKITTI encoding: majority class | instance << 16), cluster (uint32,
// 0 = none) and occupancy (float32 probability).

#include <cstdint>
#include <string>
#include <vector>

#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::io {

struct CellPoint {
  float x = 0.f, y = 0.f, z = 0.f;
  uint32_t label = 0;
  uint32_t cluster = 0;
  float occupancy = 0.f;
};

/// The occupied leaves of `tree` in the tree's depth-first order.
std::vector<CellPoint> occupiedCellPoints(const ClusteredNdtOcTree& tree);

enum class CloudEncoding : uint8_t { Binary, Ascii };

/// A PCD file (PCL's header writer; binary or ascii data), crash-safe
/// (temporary file + rename); throws cndt::FileError.
void writeCellsPcd(const std::string& path, const std::vector<CellPoint>& cells,
                   CloudEncoding encoding = CloudEncoding::Binary);

/// A PLY file (binary little-endian or ascii), crash-safe; throws
/// cndt::FileError.
void writeCellsPly(const std::string& path, const std::vector<CellPoint>& cells,
                   CloudEncoding encoding = CloudEncoding::Binary);

}  // namespace cndt::io
