// Native .ot files: exact round trips through the file constructor and
// OctoMap's factory, and clear errors (never a crash) for bad files.

#include <gtest/gtest.h>
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "FileBytes.h"
#include "SyntheticScene.h"
#include "TempDir.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/KittiFormat.h"

namespace cndt {
namespace {

using test::readFile;
using test::writeFile;

// A labelled NDT-OM map of the real scan with the moving car, at an odd
// resolution and non-default settings, so a lossy round trip would show.
ClusteredNdtOcTree labelledMap() {
  const std::string seq = test::dataPath("semantickitti/sequences/07");
  const auto bin = io::readKittiBin(seq + "/velodyne/000964.bin");
  const auto labels = io::readKittiLabels(seq + "/labels/000964.label", static_cast<long long>(bin.size()));
  octomap::Pointcloud pc;
  for (const auto& p : bin) pc.push_back(p.x(), p.y(), p.z());
  ClusteredNdtOcTree tree(0.3517);
  tree.setUpdateMode(UpdateMode::NdtOm);
  NdtSensorModel model;
  model.eta = 0.33;
  model.clamp_min_log_odds = -31.5;
  model.max_range_m = 80.0;
  tree.setSensorModel(model);
  ClusteringSettings clustering;
  clustering.instance_aware = true;
  clustering.membership_test = MembershipTest::PearsonPValue;
  clustering.clusterable_classes = {10, 252};
  tree.setClusteringSettings(clustering);
  tree.setProbHit(0.71);
  tree.insertPointCloud(pc, labels, octomap::point3d(0, 0, 0));
  tree.insertPointCloud(pc, labels, octomap::point3d(0.5f, 0, 0));
  return tree;
}

TEST(TreeIo, RoundTripThroughTheFileConstructorIsExact) {
  test::TempDir dir;
  const ClusteredNdtOcTree tree = labelledMap();
  ASSERT_GT(tree.payloadCellCount(), 1000u);
  const std::string path = dir.file("map.ot");
  ASSERT_TRUE(tree.write(path));
  const ClusteredNdtOcTree loaded(path);
  EXPECT_TRUE(loaded == tree);
  EXPECT_EQ(loaded.getResolution(), 0.3517);
  EXPECT_EQ(loaded.getUpdateMode(), UpdateMode::NdtOm);
  EXPECT_EQ(loaded.getSensorModel().eta, 0.33);
  EXPECT_EQ(loaded.getSensorModel().clamp_min_log_odds, -31.5);
  EXPECT_EQ(loaded.getClusteringSettings().membership_test, MembershipTest::PearsonPValue);
  EXPECT_TRUE(loaded.getClusteringSettings().instance_aware);
  EXPECT_EQ(loaded.getProbHit(), tree.getProbHit());
  EXPECT_EQ(loaded.scanCount(), 2u);
  EXPECT_EQ(loaded.payloadCellCount(), tree.payloadCellCount());
  // Derived state comes back too: the same Gaussians are valid.
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    const auto* other = loaded.search(it.getKey());
    ASSERT_NE(other, nullptr);
    ASSERT_EQ(it->hasGaussian(), other->hasGaussian());
  }
  // Writing the loaded map gives the same bytes.
  ASSERT_TRUE(loaded.write(dir.file("again.ot")));
  EXPECT_EQ(readFile(path), readFile(dir.file("again.ot")));
}

TEST(TreeIo, AbstractOcTreeReadReturnsAClusteredNdtOcTree) {
  test::TempDir dir;
  const ClusteredNdtOcTree tree = labelledMap();
  const std::string path = dir.file("map.ot");
  tree.write(path);
  std::unique_ptr<octomap::AbstractOcTree> read(octomap::AbstractOcTree::read(path));
  ASSERT_NE(read, nullptr);
  EXPECT_EQ(read->getTreeType(), "ClusteredNdtOcTree");
  auto* typed = dynamic_cast<ClusteredNdtOcTree*>(read.get());
  ASSERT_NE(typed, nullptr);
  EXPECT_TRUE(*typed == tree);
}

TEST(TreeIo, EmptyMapRoundTrips) {
  test::TempDir dir;
  ClusteredNdtOcTree empty(0.2);
  empty.setUpdateMode(UpdateMode::OctoMap);
  empty.write(dir.file("empty.ot"));
  const ClusteredNdtOcTree loaded(dir.file("empty.ot"));
  EXPECT_TRUE(loaded == empty);
  EXPECT_EQ(loaded.size(), 0u);
}

TEST(TreeIo, EveryTruncationIsAClearError) {
  test::TempDir dir;
  const ClusteredNdtOcTree tree = labelledMap();
  const std::string path = dir.file("map.ot");
  tree.write(path);
  const std::string bytes = readFile(path);
  const std::string cut = dir.file("cut.ot");
  std::mt19937 rng(2);
  std::vector<size_t> lengths = {0, 1, 10, 40, bytes.size() - 1, bytes.size() - 4, bytes.size() - 9};
  for (int i = 0; i < 40; ++i) lengths.push_back(std::uniform_int_distribution<size_t>(0, bytes.size() - 1)(rng));
  for (size_t len : lengths) {
    writeFile(cut, bytes.substr(0, len));
    try {
      ClusteredNdtOcTree t(cut);
      ADD_FAILURE() << "a map cut at " << len << " of " << bytes.size() << " bytes loaded";
    } catch (const MapFormatError& e) {
      EXPECT_NE(std::string(e.what()).find(cut), std::string::npos) << e.what();
    }
  }
}

TEST(TreeIo, CorruptBytesAreDetected) {
  test::TempDir dir;
  const ClusteredNdtOcTree tree = labelledMap();
  const std::string path = dir.file("map.ot");
  tree.write(path);
  const std::string bytes = readFile(path);
  const size_t data_start = bytes.find("data\n") + 5;
  std::mt19937 rng(9);
  const std::string bad = dir.file("bad.ot");
  for (int i = 0; i < 60; ++i) {
    std::string flipped = bytes;
    const size_t at = std::uniform_int_distribution<size_t>(data_start, bytes.size() - 1)(rng);
    flipped[at] = static_cast<char>(flipped[at] ^ (1 << (i % 8)));
    writeFile(bad, flipped);
    EXPECT_THROW(ClusteredNdtOcTree t(bad), MapFormatError) << "byte " << at;
    std::istringstream in(flipped);
    EXPECT_THROW(delete octomap::AbstractOcTree::read(in), MapFormatError) << "byte " << at;
  }
}

// An octomap::OcTree .ot loads (occupancy only: tests/test_octomap_files.cpp);
// another tree type's is named in the error.
TEST(TreeIo, AnotherTreeTypeIsNamedInTheError) {
  test::TempDir dir;
  octomap::ColorOcTree color(0.1);
  color.updateNode(octomap::point3d(1, 1, 1), true);
  color.write(dir.file("color.ot"));
  try {
    ClusteredNdtOcTree t(dir.file("color.ot"));
    ADD_FAILURE() << "color.ot loaded";
  } catch (const MapFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("ColorOcTree"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(dir.file("color.ot")), std::string::npos) << e.what();
  }
  writeFile(dir.file("text.ot"), "hello\nworld\n");
  EXPECT_THROW(ClusteredNdtOcTree t(dir.file("text.ot")), MapFormatError);
  EXPECT_THROW(ClusteredNdtOcTree t(dir.file("missing.ot")), FileError);
}

TEST(TreeIo, WriteIntoAMissingFolderThrowsAndWritesNothing) {
  test::TempDir dir;
  ClusteredNdtOcTree tree(0.5);
  EXPECT_THROW(tree.write(dir.file("nope/map.ot")), FileError);
  EXPECT_THROW(tree.writeBinary(dir.file("nope/map.bt")), FileError);
}

TEST(TreeIo, BinaryExportReadsBackAsOcTree) {
  test::TempDir dir;
  ClusteredNdtOcTree tree = labelledMap();
  const ClusteredNdtOcTree before(tree);
  ASSERT_TRUE(tree.writeBinary(dir.file("map.bt")));
  EXPECT_TRUE(tree == before);  // in the NDT modes writeBinary leaves the map as it is
  octomap::OcTree reference(0.1);
  ASSERT_TRUE(reference.readBinary(dir.file("map.bt")));
  EXPECT_DOUBLE_EQ(reference.getResolution(), 0.3517);
  size_t checked = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it, ++checked) {
    const auto* node = reference.search(it.getKey());
    ASSERT_NE(node, nullptr);
    EXPECT_EQ(reference.isNodeOccupied(node), tree.isNodeOccupied(*it));
  }
  EXPECT_GT(checked, 1000u);
}

}  // namespace
}  // namespace cndt
