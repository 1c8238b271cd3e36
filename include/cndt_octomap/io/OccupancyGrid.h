#pragma once
// A 2D occupancy grid of a map for navigation stacks: the map's columns
// within a height band, one state per pixel (occupied, free, unknown), and a
// writer of the PGM + YAML pair that ROS map_server (and Nav2's) loads.
//
// The projection (projectToGrid) is pure computation; only
// writeMapServerMap touches files.
//
// Projection rule. The grid's pixels are the map's finest columns (one pixel
// per resolution x resolution column, aligned with the tree's keys). A leaf
// takes part when it is "in the band" [z_min, z_max]:
//   - an occupied leaf that holds points (an NDT mean) is in the band when
//     the mean's z is: the obstacle is where its points are. At 0.6 m a
//     voxel often holds both the road surface and the lowest 20 cm of a car;
//     the mean tells the two apart where the voxel's extent cannot;
//   - any other leaf (free leaves, occupied leaves without points, such as
//     those of a map read from a .bt) is in the band when the centre of one
//     of the finest voxels it covers is. A pruned leaf of 2^k cells a side
//     thus counts for every column under it, and for the band only when one
//     of its voxel layers lies in it.
// A leaf is occupied when its probability is at least occupied_threshold and
// free when it is below free_threshold (both default to the map's own
// occupancy threshold, so "occupied" means isNodeOccupied); a leaf between
// the two is treated as unobserved. A pixel is then
//   Occupied  if an occupied leaf in the band covers it,
//   Free      if none does and a free leaf in the band covers it,
//   Unknown   otherwise (nothing in the band was observed there).
// Occupied wins: one obstacle anywhere between z_min and z_max blocks the
// column, as it would block a vehicle of that height.
//
// The grid spans the bounding box of the leaves in the band (snapped to the
// columns); pixels inside it that no leaf covers are Unknown.
//
// Default band. The band follows the ground: estimateGroundHeight() finds
// the ground as the most common height of the occupied cells (a street
// map's largest horizontal surface is the road; walls and trees spread over
// many heights) and the band is [ground + 0.3 m, ground + 2.0 m]: above
// kerbs (0.1-0.2 m) and road roughness, up to above a car's roof (about
// 1.5 m) and a roof-mounted LiDAR (KITTI's sits 1.73 m above the road).
// One band serves the whole map, so a map of a steep street needs an explicit
// band or a map per section.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/Errors.h"

namespace cndt::io {

enum class GridCellState : uint8_t { Unknown = 0, Free = 1, Occupied = 2 };

/// "unknown", "free", "occupied".
const char* toString(GridCellState state);

struct GridProjectionSettings {
  /// The height band, metres in the map frame, both ends included. Unset:
  /// ground + min_height_above_ground_m and ground +
  /// max_height_above_ground_m, the ground from estimateGroundHeight().
  std::optional<double> z_min;
  std::optional<double> z_max;
  /// The band relative to the estimated ground, used for an unset end (m).
  double min_height_above_ground_m = 0.3;
  double max_height_above_ground_m = 2.0;
  /// Occupancy probability at or above which a leaf is an obstacle; unset:
  /// the map's occupancy threshold (getOccupancyThres(), 0.5 by default).
  std::optional<double> occupied_threshold;
  /// Probability below which a leaf is free; unset: occupied_threshold.
  /// Leaves in between count as unobserved.
  std::optional<double> free_threshold;
};

/// The grid, in the layout of ROS's nav_msgs/OccupancyGrid: row-major, x
/// fastest, row 0 at the lowest y (the writer flips it for the image, whose
/// top row is the highest y).
struct OccupancyGrid2D {
  size_t width = 0;   ///< pixels along x
  size_t height = 0;  ///< pixels along y
  double resolution = 0.0;  ///< metres per pixel (the map's resolution)
  /// Map-frame position (m) of the lower-left corner of pixel (0, 0): the
  /// `origin` of map_server's YAML.
  double origin_x = 0.0;
  double origin_y = 0.0;
  double z_min = 0.0;  ///< the band used (m)
  double z_max = 0.0;
  /// The ground height found, when an end of the band was derived from it.
  std::optional<double> ground_z;
  double occupied_threshold = 0.5;  ///< the thresholds used (probabilities)
  double free_threshold = 0.5;
  /// width * height states; cells[x + y * width].
  std::vector<GridCellState> cells;
  /// The highest occupancy probability of the leaves in the band that
  /// decided the pixel (occupied or free ones); NaN where Unknown.
  std::vector<float> occupancy;

  GridCellState at(size_t x, size_t y) const { return cells[x + y * width]; }
  /// The pixel of a map-frame position; false when it is outside the grid.
  bool pixelOf(double x, double y, size_t& px, size_t& py) const;
  size_t count(GridCellState state) const;
};

/// projectToGrid found no leaf in the band (or no occupied cell to find the
/// ground from): there is nothing to draw.
class EmptyGridError : public Error {
 public:
  using Error::Error;
};

/// The ground height (m, map frame): the mean height of the occupied cells in
/// the most populated 0.1 m height bin (a cell's height: its NDT mean's z,
/// or the centre of each voxel layer it covers when it holds no points; a
/// pruned leaf weighs as the columns it covers). Empty when the map has no
/// occupied cell.
std::optional<double> estimateGroundHeight(const ClusteredNdtOcTree& tree);

/// The map's 2D grid under `settings` (the rule above). Throws
/// std::invalid_argument for a bad setting (z_min >= z_max, non-finite
/// heights, thresholds outside (0, 1) or free_threshold > occupied_threshold)
/// and EmptyGridError when nothing of the map lies in the band.
OccupancyGrid2D projectToGrid(const ClusteredNdtOcTree& tree, const GridProjectionSettings& settings = {});

/// map_saver's pixel values, which map_server reads back (trinary mode,
/// negate 0, occupied_thresh 0.65, free_thresh 0.196) as the same states.
constexpr uint8_t kPgmOccupied = 0;
constexpr uint8_t kPgmFree = 254;
constexpr uint8_t kPgmUnknown = 205;
constexpr double kYamlOccupiedThresh = 0.65;
constexpr double kYamlFreeThresh = 0.196;

/// The YAML that goes with an image: `pgm_path` with its extension replaced
/// by ".yaml" (map.pgm -> map.yaml).
std::string mapServerYamlPath(const std::string& pgm_path);

/// Writes the grid as a binary PGM (P5, 8 bit; top row = highest y) at
/// `pgm_path` and the map_server YAML beside it (mapServerYamlPath): image
/// (the PGM's file name, relative to the YAML), resolution, origin
/// [x, y, 0], negate 0, occupied_thresh, free_thresh, mode trinary. Each file
/// is written crash-safely (temporary file + rename), the image first, so
/// the YAML never names a missing or half-written image. Throws
/// cndt::FileError; std::invalid_argument for an empty grid.
void writeMapServerMap(const OccupancyGrid2D& grid, const std::string& pgm_path);

}  // namespace cndt::io
