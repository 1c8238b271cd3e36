#pragma once
// The cross-section of an ordinary street, symmetric about y = 0: lanes in
// both directions (traffic keeps right: +x on the -y side), optional bike
// lanes and parking strips, raised sidewalks behind a kerb, terrain beyond,
// and the buildings, trees and street lights that line it.

#include "Random.h"
#include "StreetBuilder.h"
#include "cndt_octomap/sim/Ground.h"

namespace cndt::sim {

struct StreetSpec {
  int lanes_per_direction = 1;
  double lane_width_m = 3.5;
  double bike_lane_width_m = 0.0;  ///< 0: no bike lanes
  bool parking_right = true;       ///< -y side
  bool parking_left = true;        ///< +y side
  double parking_width_m = 2.3;
  double sidewalk_width_m = 3.0;
  double kerb_height_m = 0.15;
};

/// Where things go on a StreetSpec's cross-section (y in m).
struct StreetLayout {
  GroundProfile ground;
  double lane_width_m = 3.5;
  int lanes_per_direction = 1;
  double bike_right_y = 0.0, bike_left_y = 0.0;        ///< bike lane centres
  double parking_right_y = 0.0, parking_left_y = 0.0;  ///< parking strip centres
  double kerb_right_y = 0.0, kerb_left_y = 0.0;        ///< kerb faces
  double sidewalk_right_outer_y = 0.0, sidewalk_left_outer_y = 0.0;

  /// Centre of lane i (0 = next to the centre line) driving +x (y < 0) or -x.
  double forwardLane(int i) const { return -(i + 0.5) * lane_width_m; }
  double backwardLane(int i) const { return (i + 0.5) * lane_width_m; }
};

StreetLayout makeStreetLayout(const StreetSpec& spec);

struct SurroundingsStyle {
  double verge_min_m = 1.5, verge_max_m = 4.0;  ///< terrain between sidewalk and buildings
  double tree_spacing_min_m = 8.0, tree_spacing_max_m = 18.0;
  double lamp_spacing_m = 30.0;
  int signs_per_100m = 2;
  double hedge_probability = 0.3;
  BuildingRowStyle buildings;
};
/// Buildings, trees, hedges, lamp posts and signs on both sides, x0..x1.
void addSurroundings(SceneBuilder& b, Rng& rng, const StreetLayout& layout, double x0, double x1,
                     const SurroundingsStyle& style = {});

}  // namespace cndt::sim
