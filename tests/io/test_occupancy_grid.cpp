// The 2D occupancy grid: the projection rule on small hand-built trees
// (bands, pruned leaves, NDT means, thresholds, extent and origin), the
// ground estimate, the PGM + YAML files read back, and a street where a
// parked car leaves: free in the C-NDT-OM grid, still occupied in the
// OctoMap-mode grid.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "FileBytes.h"
#include "SceneRunner.h"
#include "TempDir.h"
#include "cndt_octomap/io/OccupancyGrid.h"

namespace cndt {
namespace {

using io::GridCellState;
using io::GridProjectionSettings;
using io::OccupancyGrid2D;

// OctoMap's own single-cell updates (setNodeValue) in a map of 1 m cells.
ClusteredNdtOcTree octoMapTree(double res = 1.0) {
  ClusteredNdtOcTree tree(res);
  tree.setUpdateMode(UpdateMode::OctoMap);
  return tree;
}

void setCell(ClusteredNdtOcTree& tree, double x, double y, double z, bool occupied) {
  tree.setNodeValue(octomap::point3d(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)),
                    occupied ? 2.0f : -2.0f);
}

GridProjectionSettings band(double z_min, double z_max) {
  GridProjectionSettings s;
  s.z_min = z_min;
  s.z_max = z_max;
  return s;
}

GridCellState stateAt(const OccupancyGrid2D& grid, double x, double y) {
  size_t px = 0, py = 0;
  if (!grid.pixelOf(x, y, px, py)) ADD_FAILURE() << "(" << x << ", " << y << ") is outside the grid";
  return grid.at(px, py);
}

// ---- the rule ------------------------------------------------------------------------

TEST(GridProjection, OccupiedWinsFreeNeedsEvidenceAndTheRestIsUnknown) {
  ClusteredNdtOcTree tree = octoMapTree();
  setCell(tree, 0.5, 0.5, 0.5, true);   // an obstacle in the band
  setCell(tree, 0.5, 0.5, 1.5, false);  // and free space above it in the same column
  setCell(tree, 1.5, 0.5, 0.5, false);  // free
  setCell(tree, 2.5, 0.5, 5.5, true);   // an obstacle above the band: no evidence here
  setCell(tree, 3.5, 2.5, 1.5, false);  // free, and the far corner of the extent
  const OccupancyGrid2D grid = io::projectToGrid(tree, band(0.0, 2.0));
  EXPECT_FALSE(grid.ground_z.has_value());
  // The extent: the leaves in the band, x 0..4 and y 0..3.
  EXPECT_EQ(grid.width, 4u);
  EXPECT_EQ(grid.height, 3u);
  EXPECT_DOUBLE_EQ(grid.origin_x, 0.0);
  EXPECT_DOUBLE_EQ(grid.origin_y, 0.0);
  EXPECT_EQ(grid.at(0, 0), GridCellState::Occupied);
  EXPECT_EQ(grid.at(1, 0), GridCellState::Free);
  EXPECT_EQ(grid.at(2, 0), GridCellState::Unknown);
  EXPECT_EQ(grid.at(3, 2), GridCellState::Free);
  EXPECT_EQ(grid.count(GridCellState::Occupied), 1u);
  EXPECT_EQ(grid.count(GridCellState::Free), 2u);
  EXPECT_EQ(grid.count(GridCellState::Unknown), 9u);
  // (setNodeValue clamps -2 to OctoMap's -1.99998)
  EXPECT_NEAR(grid.occupancy[0], octomap::probability(2.0f), 1e-4);
  EXPECT_NEAR(grid.occupancy[1], octomap::probability(-2.0f), 1e-4);
  EXPECT_TRUE(std::isnan(grid.occupancy[2]));

  // The band decides: with the obstacle's layer out, its column is free.
  const OccupancyGrid2D above = io::projectToGrid(tree, band(1.2, 1.8));
  EXPECT_EQ(stateAt(above, 0.5, 0.5), GridCellState::Free);
  // The high obstacle alone in its band.
  const OccupancyGrid2D high = io::projectToGrid(tree, band(5.0, 6.0));
  EXPECT_EQ(high.width * high.height, 1u);
  EXPECT_DOUBLE_EQ(high.origin_x, 2.0);
  EXPECT_EQ(high.at(0, 0), GridCellState::Occupied);
}

TEST(GridProjection, AVoxelIsInTheBandWhenItsCentreIs) {
  ClusteredNdtOcTree tree = octoMapTree();
  setCell(tree, 0.5, 0.5, 0.5, true);  // centre 0.5
  setCell(tree, 1.5, 0.5, 0.5, false);
  // Both ends included; a band between two centres holds no voxel.
  EXPECT_EQ(stateAt(io::projectToGrid(tree, band(0.5, 0.9)), 0.5, 0.5), GridCellState::Occupied);
  EXPECT_EQ(stateAt(io::projectToGrid(tree, band(0.1, 0.5)), 0.5, 0.5), GridCellState::Occupied);
  EXPECT_THROW(io::projectToGrid(tree, band(0.51, 1.49)), io::EmptyGridError);
  EXPECT_THROW(io::projectToGrid(tree, band(-0.4, 0.49)), io::EmptyGridError);
}

TEST(GridProjection, PrunedLeavesCoverEveryColumnAndLayerUnderThem) {
  ClusteredNdtOcTree tree = octoMapTree(0.5);
  // A 4 m cube of free space (8 x 8 x 8 cells) collapses into one leaf.
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k) setCell(tree, 0.25 + 0.5 * i, 0.25 + 0.5 * j, 0.25 + 0.5 * k, false);
  size_t leaves = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    ++leaves;
    EXPECT_DOUBLE_EQ(it.getSize(), 4.0);
  }
  ASSERT_EQ(leaves, 1u) << "the test needs a pruned leaf";
  // Any band that meets one of its layers shows all of its columns as free,
  // the top layer alone included.
  for (const auto& [lo, hi] : {std::pair<double, double>{0.0, 0.3}, {3.7, 3.8}, {-10.0, 10.0}}) {
    const OccupancyGrid2D grid = io::projectToGrid(tree, band(lo, hi));
    EXPECT_EQ(grid.width, 8u) << lo;
    EXPECT_EQ(grid.height, 8u) << lo;
    EXPECT_DOUBLE_EQ(grid.origin_x, 0.0);
    EXPECT_DOUBLE_EQ(grid.origin_y, 0.0);
    EXPECT_EQ(grid.count(GridCellState::Free), 64u) << lo;
  }
  EXPECT_THROW(io::projectToGrid(tree, band(4.1, 5.0)), io::EmptyGridError);
  // One obstacle cell inside expands the leaf; only its own pixel turns occupied.
  setCell(tree, 1.25, 2.75, 1.75, true);
  const OccupancyGrid2D grid = io::projectToGrid(tree, band(1.0, 2.0));
  EXPECT_EQ(grid.count(GridCellState::Occupied), 1u);
  EXPECT_EQ(grid.count(GridCellState::Free), 63u);
  EXPECT_EQ(stateAt(grid, 1.25, 2.75), GridCellState::Occupied);
}

TEST(GridProjection, NegativeCoordinatesGiveTheLowerCornerAsOrigin) {
  ClusteredNdtOcTree tree = octoMapTree(0.2);
  setCell(tree, -3.05, -7.95, 0.1, true);  // key column x [-3.2, -3.0), y [-8.0, -7.8)
  setCell(tree, 1.01, 2.19, 0.1, false);   // x [1.0, 1.2), y [2.0, 2.2)
  const OccupancyGrid2D grid = io::projectToGrid(tree, band(0.0, 0.2));
  EXPECT_NEAR(grid.origin_x, -3.2, 1e-9);
  EXPECT_NEAR(grid.origin_y, -8.0, 1e-9);
  EXPECT_EQ(grid.width, 22u);
  EXPECT_EQ(grid.height, 51u);
  EXPECT_EQ(grid.at(0, 0), GridCellState::Occupied);
  EXPECT_EQ(grid.at(21, 50), GridCellState::Free);
  EXPECT_EQ(stateAt(grid, 1.1, 2.1), GridCellState::Free);
  size_t px = 0, py = 0;
  EXPECT_FALSE(grid.pixelOf(-3.21, 0.0, px, py));
  EXPECT_FALSE(grid.pixelOf(0.0, 2.21, px, py));
}

// Occupied cells with points count at their points' mean height: the road
// surface at the bottom of a voxel whose centre is in the band is not an
// obstacle, a box's bottom in the same voxel layer is.
TEST(GridProjection, OccupiedCellsWithPointsCountAtTheirMeanHeight) {
  ClusteredNdtOcTree tree = octoMapTree(1.0);
  octomap::Pointcloud points;
  std::vector<uint32_t> labels;
  for (int i = 0; i < 5; ++i) {
    points.push_back(0.3f + 0.1f * i, 0.5f, 0.05f);  // road, voxel z [0, 1), mean 0.05
    labels.push_back(makeLabel(40, 0));
    points.push_back(2.3f + 0.1f * i, 0.5f, 0.6f);  // a box, same voxel layer, mean 0.6
    labels.push_back(makeLabel(10, 1));
  }
  tree.insertPointCloud(points, labels, octomap::point3d(1.5f, 0.5f, 4.5f));
  const auto* road = tree.search(octomap::point3d(0.5f, 0.5f, 0.5f));
  ASSERT_TRUE(road && tree.isNodeOccupied(road) && road->getPointCount() > 0.0f);
  const OccupancyGrid2D grid = io::projectToGrid(tree, band(0.3, 2.0));
  EXPECT_EQ(stateAt(grid, 0.5, 0.5), GridCellState::Free);  // the rays above the road
  EXPECT_EQ(stateAt(grid, 2.5, 0.5), GridCellState::Occupied);
  // Without the points (a map read from a .bt) the voxel centre decides.
  ClusteredNdtOcTree bare = octoMapTree(1.0);
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) bare.setNodeValue(it.getKey(), it->getLogOdds());
  EXPECT_EQ(stateAt(io::projectToGrid(bare, band(0.3, 2.0)), 0.5, 0.5), GridCellState::Occupied);
}

TEST(GridProjection, ThresholdsLeaveUncertainCellsUnobserved) {
  ClusteredNdtOcTree tree = octoMapTree();
  tree.setNodeValue(octomap::point3d(0.5f, 0.5f, 0.5f), octomap::logodds(0.6));
  tree.setNodeValue(octomap::point3d(1.5f, 0.5f, 0.5f), octomap::logodds(0.3));
  EXPECT_EQ(io::projectToGrid(tree, band(0, 1)).at(0, 0), GridCellState::Occupied);  // the map's 0.5
  GridProjectionSettings s = band(0, 1);
  s.occupied_threshold = 0.7;
  OccupancyGrid2D grid = io::projectToGrid(tree, s);
  EXPECT_EQ(grid.at(0, 0), GridCellState::Free);  // free_threshold follows: 0.6 < 0.7
  s.free_threshold = 0.4;
  grid = io::projectToGrid(tree, s);
  EXPECT_EQ(grid.at(0, 0), GridCellState::Unknown);
  EXPECT_TRUE(std::isnan(grid.occupancy[0]));
  EXPECT_EQ(grid.at(1, 0), GridCellState::Free);
  EXPECT_DOUBLE_EQ(grid.occupied_threshold, 0.7);
  EXPECT_DOUBLE_EQ(grid.free_threshold, 0.4);
  // The map's own threshold is the default.
  tree.setOccupancyThres(0.65);
  EXPECT_EQ(io::projectToGrid(tree, band(0, 1)).at(0, 0), GridCellState::Free);
}

TEST(GridProjection, BadSettingsAndEmptyMapsAreTypedErrors) {
  ClusteredNdtOcTree tree = octoMapTree();
  EXPECT_THROW(io::projectToGrid(tree, band(0, 1)), io::EmptyGridError);  // no leaf at all
  EXPECT_THROW(io::projectToGrid(tree), io::EmptyGridError);              // no ground to find
  setCell(tree, 0.5, 0.5, 0.5, true);
  EXPECT_THROW(io::projectToGrid(tree, band(1, 1)), std::invalid_argument);
  EXPECT_THROW(io::projectToGrid(tree, band(2, 1)), std::invalid_argument);
  EXPECT_THROW(io::projectToGrid(tree, band(0, NAN)), std::invalid_argument);
  for (const double p : {0.0, 1.0, -0.5, 2.0}) {
    GridProjectionSettings s = band(0, 1);
    s.occupied_threshold = p;
    EXPECT_THROW(io::projectToGrid(tree, s), std::invalid_argument) << p;
  }
  GridProjectionSettings s = band(0, 1);
  s.occupied_threshold = 0.6;
  s.free_threshold = 0.7;
  EXPECT_THROW(io::projectToGrid(tree, s), std::invalid_argument);
  try {
    io::projectToGrid(tree, band(10, 11));
    FAIL() << "no leaf lies in the band";
  } catch (const io::EmptyGridError& e) {
    EXPECT_NE(std::string(e.what()).find("10 to 11"), std::string::npos) << e.what();
  }
}

// ---- the ground and the default band ------------------------------------------------------

TEST(GridGround, TheRoadIsTheMostCommonHeightAndTheDefaultBandStartsAboveIt) {
  ClusteredNdtOcTree tree = octoMapTree(0.5);
  // A road at -1.73 m (KITTI's map frame is the sensor's), 20 x 10 m, seen
  // by a sensor at the origin; a wall along y = 5 and a car-sized block.
  octomap::Pointcloud points;
  std::vector<uint32_t> labels;
  auto add = [&](double x, double y, double z, uint32_t label) {
    points.push_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    labels.push_back(label);
  };
  for (double x = -9.9; x < 10; x += 0.25)
    for (double y = -4.9; y < 4.5; y += 0.25) {
      const bool under_car = x > 2 && x < 6 && y > 1 && y < 3;
      if (!under_car) add(x, y, -1.73, makeLabel(40, 0));
    }
  for (double x = -9.9; x < 10; x += 0.25)
    for (double z = -1.6; z < 3; z += 0.25) add(x, 4.8, z, makeLabel(50, 0));
  for (double x = 2.1; x < 6; x += 0.25)
    for (double y = 1.1; y < 3; y += 0.25) add(x, y, -0.3, makeLabel(10, 1));  // the car's roof
  tree.insertPointCloud(points, labels, octomap::point3d(0.f, -3.f, 0.f));
  const std::optional<double> ground = io::estimateGroundHeight(tree);
  ASSERT_TRUE(ground.has_value());
  EXPECT_NEAR(*ground, -1.73, 0.05);

  const OccupancyGrid2D grid = io::projectToGrid(tree);
  ASSERT_TRUE(grid.ground_z.has_value());
  EXPECT_NEAR(grid.z_min, *ground + 0.3, 1e-12);
  EXPECT_NEAR(grid.z_max, *ground + 2.0, 1e-12);
  EXPECT_EQ(stateAt(grid, -5.0, -2.0), GridCellState::Free);     // the road
  EXPECT_EQ(stateAt(grid, 4.0, 2.0), GridCellState::Occupied);   // the car
  EXPECT_EQ(stateAt(grid, 0.0, 4.8), GridCellState::Occupied);   // the wall
  // An explicit end overrides only itself.
  GridProjectionSettings s;
  s.z_max = -0.5;  // below the roof
  const OccupancyGrid2D low = io::projectToGrid(tree, s);
  EXPECT_NEAR(low.z_min, *ground + 0.3, 1e-12);
  EXPECT_NE(stateAt(low, 4.0, 2.0), GridCellState::Occupied);  // under the roof
  EXPECT_EQ(stateAt(low, 0.0, 4.8), GridCellState::Occupied);
}

TEST(GridGround, AMapWithoutOccupiedCellsHasNoGround) {
  ClusteredNdtOcTree tree = octoMapTree();
  EXPECT_FALSE(io::estimateGroundHeight(tree).has_value());
  setCell(tree, 0.5, 0.5, 0.5, false);
  EXPECT_FALSE(io::estimateGroundHeight(tree).has_value());
  setCell(tree, 3.5, 0.5, 2.5, true);
  ASSERT_TRUE(io::estimateGroundHeight(tree).has_value());
  EXPECT_DOUBLE_EQ(*io::estimateGroundHeight(tree), 2.5);  // a cell without points: its centre
}

// ---- the files ----------------------------------------------------------------------------

struct Pgm {
  std::string magic;
  std::vector<std::string> comments;
  size_t width = 0, height = 0, max_value = 0;
  std::string pixels;
};

// The PGM reader netpbm and map_server's image loader implement: tokens
// separated by whitespace, '#' comments to the end of the line, then one
// whitespace byte and the raster.
Pgm readPgm(const std::string& bytes) {
  Pgm pgm;
  size_t i = 0;
  auto token = [&]() {
    for (;;) {
      while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
      if (i < bytes.size() && bytes[i] == '#') {
        const size_t eol = bytes.find('\n', i);
        pgm.comments.push_back(bytes.substr(i, eol - i));
        i = eol;
        continue;
      }
      break;
    }
    const size_t start = i;
    while (i < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
    return bytes.substr(start, i - start);
  };
  pgm.magic = token();
  pgm.width = std::stoul(token());
  pgm.height = std::stoul(token());
  pgm.max_value = std::stoul(token());
  pgm.pixels = bytes.substr(i + 1);
  return pgm;
}

TEST(MapServerFiles, ImageAndYamlAreWhatMapServerReads) {
  ClusteredNdtOcTree tree = octoMapTree(0.2);
  setCell(tree, -1.1, -0.1, 0.5, true);  // pixel (0, 0): the bottom-left, the image's last row
  setCell(tree, -0.9, -0.1, 0.5, false);
  setCell(tree, -0.5, 0.5, 0.5, false);  // the top-right, the image's first row
  const OccupancyGrid2D grid = io::projectToGrid(tree, band(0.0, 1.0));
  ASSERT_EQ(grid.width, 4u);
  ASSERT_EQ(grid.height, 4u);
  test::TempDir dir;
  const std::string pgm_path = dir.file("street map.pgm");
  io::writeMapServerMap(grid, pgm_path);

  const Pgm pgm = readPgm(test::readFile(pgm_path));
  EXPECT_EQ(pgm.magic, "P5");
  EXPECT_EQ(pgm.width, 4u);
  EXPECT_EQ(pgm.height, 4u);
  EXPECT_EQ(pgm.max_value, 255u);
  ASSERT_EQ(pgm.pixels.size(), 16u);
  auto pixel = [&](size_t col, size_t image_row) { return static_cast<uint8_t>(pgm.pixels[image_row * 4 + col]); };
  EXPECT_EQ(pixel(0, 3), io::kPgmOccupied);
  EXPECT_EQ(pixel(1, 3), io::kPgmFree);
  EXPECT_EQ(pixel(3, 0), io::kPgmFree);
  EXPECT_EQ(pixel(3, 3), io::kPgmUnknown);
  EXPECT_EQ(pixel(0, 0), io::kPgmUnknown);
  size_t by_value[256] = {};
  for (const char c : pgm.pixels) ++by_value[static_cast<uint8_t>(c)];
  EXPECT_EQ(by_value[0], 1u);
  EXPECT_EQ(by_value[254], 2u);
  EXPECT_EQ(by_value[205], 13u);
  // map_server's trinary reading: p = (255 - value) / 255 (negate 0), occupied
  // above occupied_thresh, free below free_thresh.
  auto read_as = [](uint8_t v) {
    const double p = (255.0 - v) / 255.0;
    return p > io::kYamlOccupiedThresh ? GridCellState::Occupied
                                       : (p < io::kYamlFreeThresh ? GridCellState::Free : GridCellState::Unknown);
  };
  EXPECT_EQ(read_as(io::kPgmOccupied), GridCellState::Occupied);
  EXPECT_EQ(read_as(io::kPgmFree), GridCellState::Free);
  EXPECT_EQ(read_as(io::kPgmUnknown), GridCellState::Unknown);

  EXPECT_EQ(test::readFile(dir.file("street map.yaml")),
            "image: \"street map.pgm\"\n"
            "mode: trinary\n"
            "resolution: 0.2\n"
            "origin: [-1.2, -0.2, 0]\n"
            "negate: 0\n"
            "occupied_thresh: 0.65\n"
            "free_thresh: 0.196\n");
  // Nothing else is left in the folder (no temporary files).
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 2u);
}

TEST(MapServerFiles, YamlPathAndErrors) {
  EXPECT_EQ(io::mapServerYamlPath("out/street.pgm"), "out/street.yaml");
  EXPECT_EQ(io::mapServerYamlPath("a.b/street"), "a.b/street.yaml");
  EXPECT_EQ(io::mapServerYamlPath(".pgm"), ".pgm.yaml");
  ClusteredNdtOcTree tree = octoMapTree();
  setCell(tree, 0.5, 0.5, 0.5, true);
  const OccupancyGrid2D grid = io::projectToGrid(tree, band(0, 1));
  test::TempDir dir;
  EXPECT_THROW(io::writeMapServerMap(grid, dir.file("missing/map.pgm")), FileError);
  EXPECT_THROW(io::writeMapServerMap(grid, dir.file("map.yaml")), std::invalid_argument);
  EXPECT_THROW(io::writeMapServerMap(OccupancyGrid2D{}, dir.file("map.pgm")), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir.file("map.pgm")));
}

// ---- a parked car leaves ---------------------------------------------------------------------

// A car parked by a wall, mapped from both sides of the street; it leaves,
// and a truck that arrives in front of its place hides most of the place
// from the one lane of the second traversal. C-NDT-OM clears the car, the
// hidden side included, so its footprint is free road in the grid; OctoMap's
// model keeps whatever no ray crossed, and a planner would still see a car.
TEST(DepartedCar, FootprintIsFreeInTheClusteredGridAndOccupiedInTheOctoMapGrid) {
  constexpr double kRes = 0.3;
  const uint32_t car = makeLabel(10, 1);
  test::Scene scene;
  scene.boxes.push_back(test::carBox(20, 5, car));  // x 17.8-22.2, y 4.1-5.9, z 0.35-1.5
  test::Box truck{Eigen::Vector3d(19.5, 3.0, 0), Eigen::Vector3d(27, 3.9, 3.5), makeLabel(18, 7)};
  truck.present = false;
  scene.boxes.push_back(truck);
  scene.boxes.push_back({Eigen::Vector3d(0, 12, 0), Eigen::Vector3d(40, 12.5, 5), makeLabel(50, 0)});
  test::LidarPattern lidar = test::hdl64(300);
  lidar.max_range = 20.0;

  ClusteredNdtOcTree cndt = test::makeMap(UpdateMode::ClusteredNdtOm, kRes);
  ClusteredNdtOcTree octo = test::makeMap(UpdateMode::OctoMap, kRes);
  auto there = test::lane(12, 28, 0, 2.0);
  const auto back = test::lane(28, 12, 8, 2.0);
  there.insert(there.end(), back.begin(), back.end());
  test::drive(scene, there, {&cndt, &octo}, lidar);
  // The pixels whose centre lies on the car's footprint (x 17.8-22.2, y 4.1-5.9).
  constexpr int kAlong = 15, kAcross = 6;
  const size_t pixels = kAlong * kAcross;
  auto footprint = [&](const OccupancyGrid2D& grid, GridCellState state) {
    size_t n = 0;
    for (int i = 0; i < kAlong; ++i)
      for (int j = 0; j < kAcross; ++j) n += stateAt(grid, 17.95 + kRes * i, 4.25 + kRes * j) == state;
    return n;
  };
  // Before it leaves, the car blocks its place in both grids: its far side
  // (y 5.6-5.9) is a line of obstacles. (NDT-OM's rays erode the flat roof,
  // seen at a grazing angle, so C-NDT-OM shows the car as an outline.)
  for (const ClusteredNdtOcTree* map : {&cndt, &octo}) {
    const OccupancyGrid2D grid = io::projectToGrid(*map);
    for (int i = 0; i < kAlong; ++i)
      EXPECT_EQ(stateAt(grid, 17.95 + kRes * i, 5.75), GridCellState::Occupied) << toString(map->getUpdateMode()) << " " << i;
  }

  scene.boxes[0].present = false;
  scene.boxes[1].present = true;
  test::drive(scene, test::lane(12, 28, 0, 2.0), {&cndt, &octo}, lidar);
  const OccupancyGrid2D cndt_grid = io::projectToGrid(cndt);
  const OccupancyGrid2D octo_grid = io::projectToGrid(octo);
  for (const OccupancyGrid2D* g : {&cndt_grid, &octo_grid}) {
    ASSERT_TRUE(g->ground_z.has_value());
    EXPECT_NEAR(*g->ground_z, 0.0, 0.05);  // the road
    EXPECT_EQ(stateAt(*g, 14.0, 2.0), GridCellState::Free);        // open road
    EXPECT_EQ(stateAt(*g, 23.0, 3.1), GridCellState::Occupied);    // the truck's side
    EXPECT_EQ(stateAt(*g, 10.0, 12.2), GridCellState::Occupied);   // the wall
  }

  const size_t cndt_occupied = footprint(cndt_grid, GridCellState::Occupied);
  const size_t cndt_free = footprint(cndt_grid, GridCellState::Free);
  const size_t octo_occupied = footprint(octo_grid, GridCellState::Occupied);
  std::printf("car footprint: %zu pixels; C-NDT-OM %zu occupied, %zu free; OctoMap mode %zu occupied\n", pixels,
              cndt_occupied, cndt_free, octo_occupied);
  EXPECT_EQ(cndt_occupied, 0u);
  EXPECT_GT(cndt_free, pixels * 3 / 4);
  EXPECT_GT(octo_occupied, pixels / 2);
}

}  // namespace
}  // namespace cndt
