#include "cndt_octomap/io/MapColors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt::io {
namespace {

uint8_t toByte(double v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 255.0))); }

// HSV (h in [0, 1), s and v in [0, 1]) to RGB.
Rgb fromHsv(double h, double s, double v) {
  const double h6 = h * 6.0;
  const int sector = static_cast<int>(h6) % 6;
  const double f = h6 - std::floor(h6);
  const double p = v * (1.0 - s), q = v * (1.0 - s * f), t = v * (1.0 - s * (1.0 - f));
  double r = v, g = t, b = p;
  switch (sector) {
    case 0: r = v; g = t; b = p; break;
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    default: r = v; g = p; b = q; break;
  }
  return {toByte(r * 255.0), toByte(g * 255.0), toByte(b * 255.0)};
}

// An integer hash with full avalanche (every input bit flips about half of
// the output bits), so neighbouring ids get unrelated colours.
uint32_t mixBits(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

}  // namespace

const char* toString(CellColoring coloring) {
  switch (coloring) {
    case CellColoring::Label: return "label";
    case CellColoring::Cluster: return "cluster";
    case CellColoring::Membership: return "membership";
    case CellColoring::Occupancy: return "occupancy";
  }
  return "unknown";
}

CellColoring cellColoringFromString(const std::string& name) {
  for (CellColoring c : {CellColoring::Label, CellColoring::Cluster, CellColoring::Membership,
                         CellColoring::Occupancy})
    if (name == toString(c)) return c;
  throw std::invalid_argument("unknown colouring '" + name +
                              "' (valid: label, cluster, membership, occupancy)");
}

Rgb labelColor(uint16_t class_id) {
  const SemanticLabel* label = findSemanticLabel(class_id);
  if (!label) label = findSemanticLabel(0);
  if (!label) return {0, 0, 0};
  return {label->r, label->g, label->b};
}

Rgb clusterColor(uint32_t cluster_id) {
  if (cluster_id == 0) return kUnclusteredColor;
  const uint32_t h = mixBits(cluster_id);
  const double hue = (h & 0xFFFFu) / 65536.0;
  const double saturation = 0.55 + 0.4 * ((h >> 16) & 0xFFu) / 255.0;  // never 0: never white or grey
  const double value = 0.7 + 0.3 * ((h >> 24) & 0xFFu) / 255.0;
  return fromHsv(hue, saturation, value);
}

Rgb rampColor(double value) {
  // Five stops of a violet-blue-green-yellow ramp whose lightness rises
  // monotonically, so the order of values survives grey-scale printing.
  static constexpr std::array<std::array<double, 3>, 5> stops = {{
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  if (!(value >= 0.0)) value = 0.0;  // also NaN
  if (value > 1.0) value = 1.0;
  const double x = value * (stops.size() - 1);
  const size_t i = std::min(static_cast<size_t>(x), stops.size() - 2);
  const double f = x - static_cast<double>(i);
  auto mix = [&](int c) { return toByte(stops[i][c] + f * (stops[i + 1][c] - stops[i][c])); };
  return {mix(0), mix(1), mix(2)};
}

}  // namespace cndt::io
