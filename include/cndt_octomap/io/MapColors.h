#pragma once
// The colour schemes of map exports (ColorOcTree for octovis, legends):
// SemanticKITTI's official label colours, a stable colour per cluster, and
// one colour ramp for values in [0, 1] (membership, occupancy probability).

#include <cstdint>
#include <string>

namespace cndt::io {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Rgb& o) const { return !(*this == o); }
};

/// How exported cells are coloured.
enum class CellColoring : uint8_t {
  Label,       ///< official SemanticKITTI colour of the cell's majority class
  Cluster,     ///< a stable pseudo-random colour per cluster id; unclustered cells grey
  Membership,  ///< colour ramp over the membership delta in [0, 1]; unclustered cells grey
  Occupancy    ///< colour ramp over the occupancy probability in [0, 1]
};
/// "label", "cluster", "membership", "occupancy".
const char* toString(CellColoring coloring);
/// Inverse of toString; throws std::invalid_argument naming the valid names.
CellColoring cellColoringFromString(const std::string& name);

/// Colour of cells outside any cluster under Cluster and Membership colouring.
constexpr Rgb kUnclusteredColor{128, 128, 128};

/// The official colour of `class_id`; classes SemanticKITTI does not define
/// get the colour of class 0 ("unlabeled", black).
Rgb labelColor(uint16_t class_id);

/// A colour that depends only on the cluster id (a hash of it picks the
/// hue), so a cluster keeps its colour across exports and runs; id 0 (no
/// cluster) is kUnclusteredColor. Never pure white, which octovis treats as
/// "no colour set".
Rgb clusterColor(uint32_t cluster_id);

/// A perceptually ordered ramp, dark violet (0) over blue and green to
/// yellow (1), for membership and occupancy. Values outside [0, 1] are
/// clamped; NaN maps to 0.
Rgb rampColor(double value);

}  // namespace cndt::io
