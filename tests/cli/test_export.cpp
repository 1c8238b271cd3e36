// `cndt export`: the outputs read back by plain OctoMap, by the library's
// own PCD reader, by a PLY parser here, and by Debian's octomap-tools.

#include <gtest/gtest.h>
#include <octomap/AbstractOcTree.h>
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "CliTestSupport.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/SemanticKittiLabels.h"
#include "cndt_octomap/io/MapColors.h"
#include "cndt_octomap/io/OccupancyGrid.h"
#include "cndt_octomap/io/Scan.h"

namespace cndt::test {
namespace {

// One map of the labelled scan with the moving car, shared by the tests of
// one process (each test reads it, none changes it).
class CliExport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const RunResult r = runCndt({"map", kitti07(), "--pose", "identity", "-o", mapPath(), "-q"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    map_ = readClusteredNdtOcTree(mapPath()).release();
  }
  static void TearDownTestSuite() {
    delete map_;
    delete dir_;
  }
  void SetUp() override { ASSERT_NE(map_, nullptr) << "the shared map could not be built"; }
  static std::string mapPath() { return dir_->file("map.ot"); }
  static std::string out(const std::string& name) { return dir_->file(name); }

  static RunResult exportTo(const std::string& name, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"export", mapPath(), "-o", out(name)};
    args.insert(args.end(), extra.begin(), extra.end());
    return runCndt(args);
  }

  // Read the way any OctoMap program (octovis) reads it.
  static std::unique_ptr<octomap::ColorOcTree> readColorTree(const std::string& path) {
    std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(path));
    auto* colored = dynamic_cast<octomap::ColorOcTree*>(tree.get());
    if (!colored) return nullptr;
    tree.release();
    return std::unique_ptr<octomap::ColorOcTree>(colored);
  }

  static TempDir* dir_;
  static ClusteredNdtOcTree* map_;
};
TempDir* CliExport::dir_ = nullptr;
ClusteredNdtOcTree* CliExport::map_ = nullptr;

size_t occupiedLeaves(const ClusteredNdtOcTree& map) {
  size_t n = 0;
  for (auto it = map.begin_leafs(), end = map.end_leafs(); it != end; ++it) n += map.isNodeOccupied(*it);
  return n;
}

TEST_F(CliExport, LabelColoursAreTheOfficialSemanticKittiColours) {
  const std::string before = readFile(mapPath());
  const RunResult r = exportTo("label.ot");
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(readFile(mapPath()), before) << "export modified the map";
  const auto colored = readColorTree(out("label.ot"));
  ASSERT_TRUE(colored) << "not read back as an octomap::ColorOcTree";
  EXPECT_DOUBLE_EQ(colored->getResolution(), map_->getResolution());
  size_t leaves = 0, moving_car = 0;
  for (auto it = colored->begin_leafs(), end = colored->end_leafs(); it != end; ++it) {
    ++leaves;
    const ClusteredNdtOcTreeNode* cell = map_->search(it.getKey(), static_cast<unsigned>(it.getDepth()));
    ASSERT_NE(cell, nullptr);
    ASSERT_TRUE(map_->isNodeOccupied(cell)) << "only occupied cells are exported by default";
    EXPECT_FLOAT_EQ(it->getLogOdds(), cell->getLogOdds());
    const SemanticLabel* label = findSemanticLabel(cell->getLabel());
    ASSERT_NE(label, nullptr) << cell->getLabel();
    const octomap::ColorOcTreeNode::Color c = it->getColor();
    ASSERT_EQ(c, octomap::ColorOcTreeNode::Color(label->r, label->g, label->b)) << label->name;
    if (cell->getLabel() == 252) {
      ++moving_car;
      EXPECT_EQ(c, octomap::ColorOcTreeNode::Color(100, 150, 245));  // SemanticKITTI's b,g,r 245,150,100
    }
  }
  EXPECT_EQ(leaves, occupiedLeaves(*map_));
  EXPECT_GT(moving_car, 0u);
}

TEST_F(CliExport, AllIncludesFreeCells) {
  const RunResult r = exportTo("all.ot", {"--all", "--color", "occupancy"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const auto colored = readColorTree(out("all.ot"));
  ASSERT_TRUE(colored);
  EXPECT_EQ(colored->getNumLeafNodes(), map_->getNumLeafNodes());
  EXPECT_EQ(colored->size(), map_->size());
  size_t free_leaves = 0;
  for (auto it = colored->begin_leafs(), end = colored->end_leafs(); it != end; ++it) {
    free_leaves += !colored->isNodeOccupied(*it);
    const io::Rgb want = io::rampColor(it->getOccupancy());
    ASSERT_EQ(it->getColor(), octomap::ColorOcTreeNode::Color(want.r, want.g, want.b));
  }
  EXPECT_GT(free_leaves, 0u);
}

TEST_F(CliExport, ClusterColoursAreOnePerCluster) {
  ASSERT_GT(map_->clusters().count(), 0u);
  const RunResult r = exportTo("cluster.ot", {"--color", "cluster"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const auto colored = readColorTree(out("cluster.ot"));
  ASSERT_TRUE(colored);
  std::map<uint32_t, std::set<std::tuple<int, int, int>>> colours_of;
  for (auto it = colored->begin_leafs(), end = colored->end_leafs(); it != end; ++it) {
    const ClusteredNdtOcTreeNode* cell = map_->search(it.getKey(), static_cast<unsigned>(it.getDepth()));
    ASSERT_NE(cell, nullptr);
    const auto c = it->getColor();
    colours_of[cell->getClusterId()].insert({c.r, c.g, c.b});
    if (cell->getClusterId() == 0) {
      ASSERT_EQ(c, octomap::ColorOcTreeNode::Color(128, 128, 128));
    }
  }
  for (const auto& [id, colours] : colours_of) EXPECT_EQ(colours.size(), 1u) << "cluster " << id;
  // The colour depends on the id alone: the same in a second export.
  const RunResult again = exportTo("cluster2.ot", {"--color", "cluster"});
  ASSERT_EQ(again.exit_code, 0);
  EXPECT_EQ(readFile(out("cluster.ot")), readFile(out("cluster2.ot")));
}

TEST_F(CliExport, MembershipColours) {
  const RunResult r = exportTo("membership.ot", {"--color", "membership"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const auto colored = readColorTree(out("membership.ot"));
  ASSERT_TRUE(colored);
  for (auto it = colored->begin_leafs(), end = colored->end_leafs(); it != end; ++it) {
    const ClusteredNdtOcTreeNode* cell = map_->search(it.getKey(), static_cast<unsigned>(it.getDepth()));
    ASSERT_NE(cell, nullptr);
    const io::Rgb want = cell->getClusterId() == 0 ? io::kUnclusteredColor : io::rampColor(cell->getMembership());
    ASSERT_EQ(it->getColor(), octomap::ColorOcTreeNode::Color(want.r, want.g, want.b));
  }
}

// The .bt goes through Debian's octomap-tools: convert_octree reads it and
// writes an OcTree .ot; compare_octrees finds that identical to a second
// round trip; and every leaf of the converted tree has the map's occupancy.
TEST_F(CliExport, BinaryTreeIsAcceptedByOctomapTools) {
  if (std::string(CNDT_CONVERT_OCTREE).empty() || std::string(CNDT_COMPARE_OCTREES).empty())
    GTEST_SKIP() << "octomap-tools not installed";
  const RunResult r = exportTo("map.bt");
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const RunResult c1 = runProgram(CNDT_CONVERT_OCTREE, {out("map.bt"), out("from-bt.ot")});
  ASSERT_EQ(c1.exit_code, 0) << describe(c1);
  const RunResult c2 = runProgram(CNDT_CONVERT_OCTREE, {out("from-bt.ot"), out("again.bt")});
  ASSERT_EQ(c2.exit_code, 0) << describe(c2);
  const RunResult c3 = runProgram(CNDT_CONVERT_OCTREE, {out("again.bt"), out("again.ot")});
  ASSERT_EQ(c3.exit_code, 0) << describe(c3);
  const RunResult cmp = runProgram(CNDT_COMPARE_OCTREES, {out("from-bt.ot"), out("again.ot")});
  ASSERT_EQ(cmp.exit_code, 0) << describe(cmp);
  EXPECT_NE(cmp.out.find("KLD: 0\n"), std::string::npos) << describe(cmp);
  EXPECT_EQ(cmp.err.find("Could not find"), std::string::npos) << describe(cmp);

  std::unique_ptr<octomap::AbstractOcTree> read(octomap::AbstractOcTree::read(out("from-bt.ot")));
  auto* octree = dynamic_cast<octomap::OcTree*>(read.get());
  ASSERT_NE(octree, nullptr);
  EXPECT_EQ(octree->size(), map_->size());
  for (auto it = map_->begin_leafs(), end = map_->end_leafs(); it != end; ++it) {
    const octomap::OcTreeNode* n = octree->search(it.getKey(), static_cast<unsigned>(it.getDepth()));
    ASSERT_NE(n, nullptr);
    ASSERT_EQ(octree->isNodeOccupied(n), map_->isNodeOccupied(*it));
  }
}

TEST_F(CliExport, PcdHasOnePointPerOccupiedCell) {
  for (const bool ascii : {false, true}) {
    const std::string name = ascii ? "cells-ascii.pcd" : "cells.pcd";
    const RunResult r = exportTo(name, ascii ? std::vector<std::string>{"--ascii"} : std::vector<std::string>{});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    // Read back with the library's PCD reader (PCL underneath), labels included.
    const auto source = io::openScanSource(out(name));
    ASSERT_TRUE(source->hasLabels());
    const io::Scan cloud = source->read(0);
    ASSERT_EQ(cloud.points.size(), occupiedLeaves(*map_));
    std::multiset<uint16_t> exported_classes, map_classes;
    for (size_t i = 0; i < cloud.points.size(); ++i) {
      exported_classes.insert(labelClass(cloud.labels[i]));
      // Each point lies in its own cell (NDT mean or cell centre).
      const ClusteredNdtOcTreeNode* cell = map_->search(cloud.points[i]);
      ASSERT_NE(cell, nullptr);
      EXPECT_TRUE(map_->isNodeOccupied(cell));
    }
    for (auto it = map_->begin_leafs(), end = map_->end_leafs(); it != end; ++it)
      if (map_->isNodeOccupied(*it)) map_classes.insert(it->getLabel());
    EXPECT_EQ(exported_classes, map_classes);
    EXPECT_GT(exported_classes.count(252), 0u);
  }
}

struct PlyVertex {
  float x, y, z;
  uint32_t label, cluster;
  float occupancy;
};

std::vector<PlyVertex> readPly(const std::string& path, std::string& header) {
  const std::string bytes = readFile(path);
  const size_t end = bytes.find("end_header\n");
  if (end == std::string::npos) return {};
  header = bytes.substr(0, end);
  const size_t count_at = header.find("element vertex ");
  const size_t n = std::stoul(header.substr(count_at + 15));
  std::vector<PlyVertex> v(n);
  const char* data = bytes.data() + end + 11;
  if (header.find("binary_little_endian") != std::string::npos) {
    if (bytes.size() - (end + 11) != n * 24) return {};
    for (size_t i = 0; i < n; ++i) {
      std::memcpy(&v[i].x, data + 24 * i, 4);  // this host is little-endian too
      std::memcpy(&v[i].y, data + 24 * i + 4, 4);
      std::memcpy(&v[i].z, data + 24 * i + 8, 4);
      std::memcpy(&v[i].label, data + 24 * i + 12, 4);
      std::memcpy(&v[i].cluster, data + 24 * i + 16, 4);
      std::memcpy(&v[i].occupancy, data + 24 * i + 20, 4);
    }
  } else {
    std::istringstream text(bytes.substr(end + 11));
    for (auto& p : v) text >> p.x >> p.y >> p.z >> p.label >> p.cluster >> p.occupancy;
    if (!text) return {};
  }
  return v;
}

TEST_F(CliExport, PlyHasOnePointPerOccupiedCell) {
  for (const bool ascii : {false, true}) {
    const std::string name = ascii ? "cells-ascii.ply" : "cells.ply";
    const RunResult r = exportTo(name, ascii ? std::vector<std::string>{"--ascii"} : std::vector<std::string>{});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    std::string header;
    const auto vertices = readPly(out(name), header);
    ASSERT_EQ(vertices.size(), occupiedLeaves(*map_)) << header;
    for (const char* property : {"property float x", "property uint label", "property uint cluster",
                                 "property float occupancy"})
      EXPECT_NE(header.find(property), std::string::npos) << property;
    for (const PlyVertex& p : vertices) {
      const ClusteredNdtOcTreeNode* cell = map_->search(p.x, p.y, p.z);
      ASSERT_NE(cell, nullptr);
      EXPECT_EQ(labelClass(p.label), cell->getLabel());
      EXPECT_EQ(p.cluster, cell->getClusterId());
      EXPECT_NEAR(p.occupancy, cell->getOccupancy(), 1e-6);
    }
  }
}

TEST_F(CliExport, UnknownFormatIsAUsageError) {
  const RunResult r = exportTo("map.xyz");
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find("map.xyz"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out("map.xyz")));
}

TEST_F(CliExport, OptionsThatDoNotApplyAreSaidSo) {
  const RunResult r = exportTo("warn.bt", {"--color", "cluster"});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.err.find("cndt: warning:"), std::string::npos) << r.err;
}


// ---- the 2D occupancy grid (.pgm + .yaml) ------------------------------------------

// The pixels of a binary PGM as map_saver writes it (no comment handling
// beyond the one line the writer puts after the magic number).
struct PgmImage {
  size_t width = 0, height = 0;
  std::string pixels;
};
PgmImage readPgmImage(const std::string& path) {
  std::istringstream in(readFile(path));
  std::string magic, comment;
  PgmImage image;
  size_t max_value = 0;
  std::getline(in, magic);
  if (magic != "P5") return {};
  if (in.peek() == '#') std::getline(in, comment);
  in >> image.width >> image.height >> max_value;
  if (!in || max_value != 255 || in.get() != '\n') return {};
  image.pixels.assign(std::istreambuf_iterator<char>(in), {});
  return image;
}

TEST_F(CliExport, GridIsTheMapsProjectionWithItsMapServerYaml) {
  const RunResult r = exportTo("grid.pgm");
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const io::OccupancyGrid2D grid = io::projectToGrid(*map_);
  const std::string summary = "occupancy grid " + std::to_string(grid.width) + " x " + std::to_string(grid.height) +
                              " pixels at 0.6 m, " + std::to_string(grid.count(io::GridCellState::Occupied)) +
                              " occupied, " + std::to_string(grid.count(io::GridCellState::Free)) + " free, " +
                              std::to_string(grid.count(io::GridCellState::Unknown)) + " unknown";
  EXPECT_NE(r.out.find(summary), std::string::npos) << r.out << "\nwanted: " << summary;
  EXPECT_NE(r.out.find("ground at"), std::string::npos) << r.out;
  const PgmImage image = readPgmImage(out("grid.pgm"));
  ASSERT_EQ(image.width, grid.width);
  ASSERT_EQ(image.height, grid.height);
  ASSERT_EQ(image.pixels.size(), grid.width * grid.height);
  for (size_t y = 0; y < grid.height; ++y)
    for (size_t x = 0; x < grid.width; ++x) {
      const auto value = static_cast<uint8_t>(image.pixels[(grid.height - 1 - y) * grid.width + x]);
      const io::GridCellState state = grid.at(x, y);
      ASSERT_EQ(value, state == io::GridCellState::Occupied ? 0 : state == io::GridCellState::Free ? 254 : 205)
          << x << ", " << y;
    }
  const std::string yaml = readFile(out("grid.yaml"));
  EXPECT_NE(yaml.find("image: \"grid.pgm\"\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("resolution: 0.6\n"), std::string::npos) << yaml;
  std::ostringstream origin;
  origin << "origin: [" << grid.origin_x << ", " << grid.origin_y << ", 0]\n";
  EXPECT_NE(yaml.find(origin.str()), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("negate: 0\n"), std::string::npos) << yaml;
}

// On the real scan the default band puts the road below it and the cars and
// buildings in it: the map is the sensor's frame, 1.73 m above the road.
// Within 20 m of the sensor: farther out the road of this scan rises by about
// half a metre, more than one band for the whole map can follow.
TEST_F(CliExport, DefaultBandKeepsTheRoadFreeAndMarksCarsAndBuildings) {
  const io::OccupancyGrid2D grid = io::projectToGrid(*map_);
  ASSERT_TRUE(grid.ground_z.has_value());
  EXPECT_NEAR(*grid.ground_z, -1.73, 0.25);
  std::map<uint16_t, std::pair<size_t, size_t>> marked;  // class: (occupied columns, cells)
  for (auto it = map_->begin_leafs(), end = map_->end_leafs(); it != end; ++it) {
    if (!map_->isNodeOccupied(*it)) continue;
    size_t px = 0, py = 0;
    const octomap::point3d c = it.getCoordinate();
    if (std::hypot(c.x(), c.y()) > 20.0 || !grid.pixelOf(c.x(), c.y(), px, py)) continue;
    auto& [occupied, cells] = marked[it->getLabel()];
    ++cells;
    occupied += grid.at(px, py) == io::GridCellState::Occupied;
  }
  auto share = [&](uint16_t label) {
    const auto& [occupied, cells] = marked[label];
    return cells == 0 ? -1.0 : static_cast<double>(occupied) / static_cast<double>(cells);
  };
  std::printf("columns marked occupied: road %.3f, sidewalk %.3f, car %.3f, building %.3f\n", share(40), share(48),
              share(10), share(50));
  EXPECT_LT(share(40), 0.1);   // road
  EXPECT_LT(share(48), 0.25);  // sidewalk (next to walls and parked cars)
  EXPECT_GT(share(10), 0.8);   // car
  EXPECT_GT(share(50), 0.8);   // building
}

TEST_F(CliExport, GridBandAndThresholdErrorsAreNamed) {
  // A band the map does not reach: an input error that names the map.
  RunResult r = exportTo("high.pgm", {"--z-min", "100", "--z-max", "101"});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find(mapPath()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("height band"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out("high.pgm")));
  EXPECT_FALSE(std::filesystem::exists(out("high.yaml")));
  // An empty band, a non-number, a probability out of range: usage errors.
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--z-min", "1", "--z-max", "1"}, {"--z-min", "0.5", "--z-max", "-1"},
        {"--z-min", "3"} /* above the default top, ground + 2 m */,
        {"--z-min", "low"}, {"--z-max", "inf"}, {"--occupied-prob", "1.5"},
        {"--occupied-prob", "0.6", "--free-prob", "0.7"}}) {
    r = exportTo("bad.pgm", bad);
    EXPECT_EQ(r.exit_code, 2) << bad[0] << " " << bad[1] << "\n" << describe(r);
    EXPECT_NE(r.err.find(bad[0]), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out("bad.pgm")));
  // Negative heights are heights (KITTI's road is at -1.7 m), not options.
  r = exportTo("low.pgm", {"--z-min", "-1.5", "--z-max", "-0.5", "-q"});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(std::filesystem::exists(out("low.yaml")));
  // Grid options on another format are ignored, and said so.
  r = exportTo("band.bt", {"--z-max", "1"});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.err.find("--z-max applies only to .pgm"), std::string::npos) << r.err;
}

TEST_F(CliExport, GridOfAMissingMapNamesIt) {
  const RunResult r = runCndt({"export", out("no-such-map.ot"), "-o", out("none.pgm")});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find("no-such-map.ot"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out("none.pgm")));
}

}  // namespace
}  // namespace cndt::test
