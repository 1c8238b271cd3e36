#include "StreetLayout.h"

#include <cmath>

namespace cndt::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint16_t kRoad = 40, kParking = 44, kSidewalk = 48, kTerrain = 72;

}  // namespace

StreetLayout makeStreetLayout(const StreetSpec& spec) {
  StreetLayout l;
  l.lane_width_m = spec.lane_width_m;
  l.lanes_per_direction = spec.lanes_per_direction;
  const double lanes_half = spec.lanes_per_direction * spec.lane_width_m;
  const double road_half = lanes_half + spec.bike_lane_width_m;
  const double park_r = spec.parking_right ? spec.parking_width_m : 0.0;
  const double park_l = spec.parking_left ? spec.parking_width_m : 0.0;
  l.bike_right_y = -(lanes_half + 0.5 * spec.bike_lane_width_m);
  l.bike_left_y = lanes_half + 0.5 * spec.bike_lane_width_m;
  l.parking_right_y = -(road_half + 0.5 * park_r);
  l.parking_left_y = road_half + 0.5 * park_l;
  l.kerb_right_y = -(road_half + park_r);
  l.kerb_left_y = road_half + park_l;
  l.sidewalk_right_outer_y = l.kerb_right_y - spec.sidewalk_width_m;
  l.sidewalk_left_outer_y = l.kerb_left_y + spec.sidewalk_width_m;

  const double kerb = spec.kerb_height_m;
  std::vector<BandSpec> bands;
  bands.push_back({0.0, kerb, kTerrain, 0.3f});
  bands.push_back({spec.sidewalk_width_m, kerb, kSidewalk, 0.35f});
  if (spec.parking_right) bands.push_back({park_r, 0.0, kParking, 0.27f});
  bands.push_back({2.0 * road_half, 0.0, kRoad, 0.22f});
  if (spec.parking_left) bands.push_back({park_l, 0.0, kParking, 0.27f});
  bands.push_back({spec.sidewalk_width_m, kerb, kSidewalk, 0.35f});
  bands.push_back({0.0, kerb, kTerrain, 0.3f});

  std::vector<LaneMarking> markings{{0.0, 0.15, false}};
  for (int i = 1; i < spec.lanes_per_direction; ++i) {
    markings.push_back({-i * spec.lane_width_m, 0.12, true});
    markings.push_back({i * spec.lane_width_m, 0.12, true});
  }
  if (spec.bike_lane_width_m > 0.0 || spec.parking_right) markings.push_back({-lanes_half, 0.12, false});
  if (spec.bike_lane_width_m > 0.0 || spec.parking_left) markings.push_back({lanes_half, 0.12, false});
  l.ground = makeCrossSection(l.sidewalk_right_outer_y, bands, std::move(markings));
  return l;
}

void addSurroundings(SceneBuilder& b, Rng& rng, const StreetLayout& l, double x0, double x1,
                     const SurroundingsStyle& style) {
  for (int side : {-1, 1}) {
    const double sidewalk_outer = side > 0 ? l.sidewalk_left_outer_y : l.sidewalk_right_outer_y;
    const double kerb = side > 0 ? l.kerb_left_y : l.kerb_right_y;
    const double verge = rng.uniform(style.verge_min_m, style.verge_max_m);
    addBuildingRow(b, rng, x0, x1, sidewalk_outer + side * verge, side, style.buildings);
    addTreeRow(b, rng, x0, x1, sidewalk_outer + side * 0.5 * verge, style.tree_spacing_min_m,
               style.tree_spacing_max_m);
    if (verge > 2.5) addHedges(b, rng, x0, x1, sidewalk_outer + side * (verge - 0.8), style.hedge_probability);
    addLampPosts(b, rng, x0, x1, kerb + side * 0.5, style.lamp_spacing_m, side);
    const int signs = static_cast<int>(std::lround(style.signs_per_100m * (x1 - x0) / 100.0));
    // Signs face the traffic that approaches on their side of the street.
    addSigns(b, rng, x0, x1, kerb + side * 0.4, signs, side > 0 ? 0.0 : kPi);
  }
}

}  // namespace cndt::sim
