// The projection of a map onto a 2D occupancy grid (the rule is stated in
// the header) and the ground estimate behind its default height band.

#include "cndt_octomap/io/OccupancyGrid.h"

#include <octomap/octomap_utils.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace cndt::io {
namespace {

// The finest keys a leaf covers along each axis: [lo, hi).
struct KeyRange {
  int lo[3];
  int hi[3];
};

KeyRange keyRangeOf(const ClusteredNdtOcTree& tree, const octomap::OcTreeKey& key, unsigned depth) {
  // A node at depth d < tree depth is keyed by the centre of its span
  // (OcTree's computeChildKey), so it covers key +- 2^(levels - 1); a leaf
  // at full depth covers its own key.
  const unsigned levels = tree.getTreeDepth() - depth;
  KeyRange r;
  for (int a = 0; a < 3; ++a) {
    const int k = key[a];
    if (levels == 0) {
      r.lo[a] = k;
      r.hi[a] = k + 1;
    } else {
      const int half = 1 << (levels - 1);
      r.lo[a] = k - half;
      r.hi[a] = k + half;
    }
  }
  return r;
}

bool holdsPoints(const ClusteredNdtOcTreeNode& leaf) { return leaf.hasPayload() && leaf.getPointCount() > 0.0f; }

// The voxel layers whose centre lies in [z_min, z_max], as keys [lo, hi);
// empty (lo >= hi) when the band falls between two centres.
std::pair<int, int> bandLayers(const ClusteredNdtOcTree& tree, double z_min, double z_max) {
  const double res = tree.getResolution();
  const double max_val = static_cast<double>(tree.coordToKey(0.0));  // the key of [0, res)
  // Start from the closed form and correct by the centres OctoMap computes,
  // so that rounding cannot move a layer in or out.
  auto centre = [&](int k) { return tree.keyToCoord(static_cast<octomap::key_type>(k)); };
  const int key_max = (1 << tree.getTreeDepth()) - 1;
  int lo = static_cast<int>(std::ceil(z_min / res - 0.5 + max_val));
  int hi = static_cast<int>(std::floor(z_max / res - 0.5 + max_val)) + 1;
  lo = std::clamp(lo, 0, key_max + 1);
  hi = std::clamp(hi, 0, key_max + 1);
  while (lo > 0 && centre(lo - 1) >= z_min) --lo;
  while (lo <= key_max && centre(lo) < z_min) ++lo;
  while (hi <= key_max && centre(hi) <= z_max) ++hi;
  while (hi > 0 && centre(hi - 1) > z_max) --hi;
  return {lo, hi};
}

void checkProbability(const char* name, double p) {
  if (!(p > 0.0 && p < 1.0))
    throw std::invalid_argument(std::string(name) + " must be a probability in (0, 1), got " +
                                std::to_string(p));
}

}  // namespace

const char* toString(GridCellState state) {
  switch (state) {
    case GridCellState::Occupied: return "occupied";
    case GridCellState::Free: return "free";
    case GridCellState::Unknown: break;
  }
  return "unknown";
}

bool OccupancyGrid2D::pixelOf(double x, double y, size_t& px, size_t& py) const {
  if (resolution <= 0.0) return false;
  const double fx = std::floor((x - origin_x) / resolution);
  const double fy = std::floor((y - origin_y) / resolution);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < static_cast<double>(width) && fy < static_cast<double>(height)))
    return false;
  px = static_cast<size_t>(fx);
  py = static_cast<size_t>(fy);
  return true;
}

size_t OccupancyGrid2D::count(GridCellState state) const {
  return static_cast<size_t>(std::count(cells.begin(), cells.end(), state));
}

std::optional<double> estimateGroundHeight(const ClusteredNdtOcTree& tree) {
  if (!tree.getRoot()) return std::nullopt;
  constexpr double kBin = 0.1;  // m: finer than a kerb, coarser than the road's roughness
  struct Bin {
    double weight = 0.0;
    double weighted_z = 0.0;
  };
  std::map<long long, Bin> bins;  // ordered: ties go to the lowest height
  auto add = [&](double z, double weight) {
    Bin& b = bins[static_cast<long long>(std::floor(z / kBin))];
    b.weight += weight;
    b.weighted_z += weight * z;
  };
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    if (holdsPoints(*it)) {
      add(it->getMean().z(), 1.0);
      continue;
    }
    const KeyRange r = keyRangeOf(tree, it.getKey(), static_cast<unsigned>(it.getDepth()));
    const double columns = static_cast<double>(r.hi[0] - r.lo[0]) * static_cast<double>(r.hi[1] - r.lo[1]);
    for (int kz = r.lo[2]; kz < r.hi[2]; ++kz)
      add(tree.keyToCoord(static_cast<octomap::key_type>(kz)), columns);
  }
  if (bins.empty()) return std::nullopt;
  const Bin* best = nullptr;
  for (const auto& [index, bin] : bins)
    if (!best || bin.weight > best->weight) best = &bin;
  return best->weighted_z / best->weight;
}

OccupancyGrid2D projectToGrid(const ClusteredNdtOcTree& tree, const GridProjectionSettings& settings) {
  OccupancyGrid2D grid;
  grid.resolution = tree.getResolution();

  // ---- settings -------------------------------------------------------------
  const double occupied_p = settings.occupied_threshold.value_or(tree.getOccupancyThres());
  const double free_p = settings.free_threshold.value_or(occupied_p);
  checkProbability("occupied threshold", occupied_p);
  checkProbability("free threshold", free_p);
  if (free_p > occupied_p)
    throw std::invalid_argument("free threshold " + std::to_string(free_p) + " is above the occupied threshold " +
                                std::to_string(occupied_p));
  grid.occupied_threshold = occupied_p;
  grid.free_threshold = free_p;
  // Compared in log-odds as isNodeOccupied does, so that the default is it exactly.
  const float occupied_log = settings.occupied_threshold ? octomap::logodds(occupied_p) : tree.getOccupancyThresLog();
  const float free_log = settings.free_threshold ? octomap::logodds(free_p) : occupied_log;

  for (const auto& [name, h] : {std::pair<const char*, double>{"minimum height above the ground",
                                                               settings.min_height_above_ground_m},
                                {"maximum height above the ground", settings.max_height_above_ground_m}})
    if (!std::isfinite(h)) throw std::invalid_argument(std::string(name) + " must be finite");
  if ((settings.z_min && !std::isfinite(*settings.z_min)) || (settings.z_max && !std::isfinite(*settings.z_max)))
    throw std::invalid_argument("the height band must be finite");
  if (!settings.z_min || !settings.z_max) {
    grid.ground_z = estimateGroundHeight(tree);
    if (!grid.ground_z)
      throw EmptyGridError(
          "the map has no occupied cell to find the ground from; give the height band (z_min and z_max) explicitly");
  }
  grid.z_min = settings.z_min.value_or(grid.ground_z.value_or(0.0) + settings.min_height_above_ground_m);
  grid.z_max = settings.z_max.value_or(grid.ground_z.value_or(0.0) + settings.max_height_above_ground_m);
  if (!(grid.z_min < grid.z_max)) {
    std::ostringstream msg;
    msg << "the height band is empty: z_min " << grid.z_min << " m is not below z_max " << grid.z_max << " m";
    throw std::invalid_argument(msg.str());
  }

  // ---- the leaves in the band ------------------------------------------------
  const auto [layer_lo, layer_hi] = bandLayers(tree, grid.z_min, grid.z_max);
  struct BandLeaf {
    KeyRange keys;
    GridCellState state;
    float probability;
  };
  std::vector<BandLeaf> in_band;
  int x_lo = std::numeric_limits<int>::max(), y_lo = x_lo;
  int x_hi = std::numeric_limits<int>::min(), y_hi = x_hi;
  if (tree.getRoot()) {
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      const float l = it->getLogOdds();
      const bool occupied = l >= occupied_log;
      const KeyRange keys = keyRangeOf(tree, it.getKey(), static_cast<unsigned>(it.getDepth()));
      bool inside;
      if (occupied && holdsPoints(*it)) {
        const double z = it->getMean().z();
        inside = z >= grid.z_min && z <= grid.z_max;
      } else {
        inside = keys.lo[2] < layer_hi && layer_lo < keys.hi[2];
      }
      if (!inside) continue;
      x_lo = std::min(x_lo, keys.lo[0]);
      y_lo = std::min(y_lo, keys.lo[1]);
      x_hi = std::max(x_hi, keys.hi[0]);
      y_hi = std::max(y_hi, keys.hi[1]);
      const GridCellState state =
          occupied ? GridCellState::Occupied : (l < free_log ? GridCellState::Free : GridCellState::Unknown);
      in_band.push_back({keys, state, static_cast<float>(it->getOccupancy())});
    }
  }
  if (in_band.empty()) {
    std::ostringstream msg;
    msg << "no cell of the map lies in the height band z " << grid.z_min << " to " << grid.z_max << " m";
    throw EmptyGridError(msg.str());
  }

  // ---- the columns ------------------------------------------------------------
  grid.width = static_cast<size_t>(x_hi - x_lo);
  grid.height = static_cast<size_t>(y_hi - y_lo);
  // The lower corner of key k is (k - key of 0) * resolution.
  const int zero_key = tree.coordToKey(0.0);
  grid.origin_x = (x_lo - zero_key) * grid.resolution;
  grid.origin_y = (y_lo - zero_key) * grid.resolution;
  grid.cells.assign(grid.width * grid.height, GridCellState::Unknown);
  grid.occupancy.assign(grid.width * grid.height, std::numeric_limits<float>::quiet_NaN());
  for (const BandLeaf& leaf : in_band) {
    if (leaf.state == GridCellState::Unknown) continue;  // between the thresholds: no evidence
    for (int ky = leaf.keys.lo[1]; ky < leaf.keys.hi[1]; ++ky) {
      const size_t row = static_cast<size_t>(ky - y_lo) * grid.width;
      for (int kx = leaf.keys.lo[0]; kx < leaf.keys.hi[0]; ++kx) {
        const size_t i = row + static_cast<size_t>(kx - x_lo);
        if (leaf.state == GridCellState::Occupied || grid.cells[i] == GridCellState::Unknown) grid.cells[i] = leaf.state;
        float& p = grid.occupancy[i];
        if (std::isnan(p) || leaf.probability > p) p = leaf.probability;
      }
    }
  }
  return grid;
}

}  // namespace cndt::io
