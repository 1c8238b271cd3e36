// OctoMap's own map files and OctoMap's reader: a .bt or a stock
// octomap::OcTree .ot opens as a ClusteredNdtOcTree (occupancy only, OctoMap
// mode) and continues in any mode; OcTree's readBinary and writeBinary
// behave as OcTree's; an empty map keeps its mode and settings through
// octomap::AbstractOcTree::read.

#include <gtest/gtest.h>
#include <octomap/AbstractOcTree.h>
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include "FileBytes.h"
#include "TempDir.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt {
namespace {

using test::readFile;
using test::writeFile;

template <class TreeA, class TreeB>
void expectSameNodes(const TreeA& a, const TreeB& b) {
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.getResolution(), b.getResolution());
  auto ia = a.begin_tree(), ea = a.end_tree();
  auto ib = b.begin_tree(), eb = b.end_tree();
  for (; ia != ea && ib != eb; ++ia, ++ib) {
    ASSERT_EQ(ia.getDepth(), ib.getDepth());
    ASSERT_EQ(ia.getKey(), ib.getKey());
    ASSERT_EQ(ia->getLogOdds(), ib->getLogOdds());
  }
  EXPECT_TRUE(ia == ea && ib == eb);
}

// A ring of points around the origin, 2-6 m out, and labels for them.
octomap::Pointcloud ring(float radius, float z) {
  octomap::Pointcloud pc;
  for (int i = 0; i < 360; i += 2) {
    const float a = static_cast<float>(i) * 3.14159265f / 180.0f;
    for (int h = 0; h < 6; ++h) pc.push_back(radius * std::cos(a), radius * std::sin(a), z + 0.15f * h);
  }
  return pc;
}

std::string geb079() { return test::dataPath("octomap/geb079.bt"); }

TEST(OctoMapFiles, ABtOpensAsOcTreeOpensIt) {
  const octomap::OcTree reference(geb079());
  const ClusteredNdtOcTree tree(geb079());
  ASSERT_GT(reference.size(), 1000u);
  expectSameNodes(tree, reference);
  EXPECT_EQ(tree.getUpdateMode(), UpdateMode::OctoMap);
  EXPECT_EQ(tree.payloadCellCount(), 0u);
  EXPECT_EQ(tree.scanCount(), 0u);
  // readClusteredNdtOcTree reads it too, from a file or a stream.
  std::istringstream in(readFile(geb079()));
  expectSameNodes(*readClusteredNdtOcTree(in, "geb079"), reference);
}

TEST(OctoMapFiles, ReadBinaryKeepsTheModeAndWritesBackOcTreesBytes) {
  octomap::OcTree reference(0.1);
  ASSERT_TRUE(reference.readBinary(geb079()));
  ClusteredNdtOcTree tree(0.3);
  tree.setUpdateMode(UpdateMode::NdtOm);
  ASSERT_TRUE(tree.readBinary(geb079()));
  expectSameNodes(tree, reference);
  EXPECT_EQ(tree.getUpdateMode(), UpdateMode::NdtOm);  // readBinary replaces the cells, not the settings
  std::ostringstream ours, theirs;
  tree.writeBinaryConst(ours);
  reference.writeBinaryConst(theirs);
  EXPECT_EQ(ours.str(), theirs.str());
  // OcTree reads what this tree writes, and this tree what it writes itself.
  test::TempDir dir;
  ASSERT_TRUE(tree.writeBinary(dir.file("again.bt")));
  octomap::OcTree back(0.1);
  ASSERT_TRUE(back.readBinary(dir.file("again.bt")));
  ClusteredNdtOcTree ours_back(dir.file("again.bt"));
  expectSameNodes(ours_back, back);
}

TEST(OctoMapFiles, AStockOcTreeOtOpensAndContinuesInEveryMode) {
  test::TempDir dir;
  octomap::OcTree stock(0.2);
  stock.insertPointCloud(ring(4.0f, -0.5f), octomap::point3d(0, 0, 0));
  stock.updateNode(octomap::point3d(1.0f, 1.0f, 1.0f), true);
  ASSERT_TRUE(stock.write(dir.file("stock.ot")));

  const ClusteredNdtOcTree opened(dir.file("stock.ot"));
  expectSameNodes(opened, stock);
  EXPECT_EQ(opened.getUpdateMode(), UpdateMode::OctoMap);
  EXPECT_EQ(opened.payloadCellCount(), 0u);

  // Continued in OctoMap mode it stays OcTree, node for node.
  const octomap::Pointcloud next = ring(5.0f, -0.2f);
  ClusteredNdtOcTree continued(opened);
  continued.insertPointCloud(next, octomap::point3d(0.3f, 0, 0));
  stock.insertPointCloud(next, octomap::point3d(0.3f, 0, 0));
  expectSameNodes(continued, stock);

  // In the NDT modes the scan's cells gain Gaussians and labels.
  for (UpdateMode mode : {UpdateMode::NdtOm, UpdateMode::ClusteredNdtOm}) {
    SCOPED_TRACE(toString(mode));
    ClusteredNdtOcTree tree(opened);
    tree.setUpdateMode(mode);
    tree.insertPointCloud(next, std::vector<uint32_t>(next.size(), makeLabel(10, 3)), octomap::point3d(0.3f, 0, 0));
    EXPECT_GT(tree.payloadCellCount(), 100u);
    EXPECT_EQ(tree.scanCount(), 1u);
    // and saved, it reloads as the native map it now is
    tree.write(dir.file("continued.ot"));
    const ClusteredNdtOcTree reloaded(dir.file("continued.ot"));
    EXPECT_TRUE(reloaded == tree);
  }
}

TEST(OctoMapFiles, AnEmptyStockOcTreeOpensEmpty) {
  test::TempDir dir;
  octomap::OcTree empty(0.25);
  ASSERT_TRUE(empty.write(dir.file("empty.ot")));
  ASSERT_TRUE(empty.writeBinary(dir.file("empty.bt")));
  for (const char* name : {"empty.ot", "empty.bt"}) {
    const ClusteredNdtOcTree tree(dir.file(name));
    EXPECT_EQ(tree.size(), 0u) << name;
    EXPECT_EQ(tree.getResolution(), 0.25) << name;
    EXPECT_EQ(tree.getUpdateMode(), UpdateMode::OctoMap) << name;
  }
}

TEST(OctoMapFiles, BadOctoMapFilesFailWithTypedErrorsAndLeaveTheMapAsItWas) {
  test::TempDir dir;
  const std::string bt = readFile(geb079());
  const size_t data = bt.find("\ndata\n") + 6;
  ClusteredNdtOcTree tree(0.5);
  tree.updateNode(octomap::point3d(1, 2, 3), true);
  const ClusteredNdtOcTree before(tree);
  auto expectRejected = [&](const std::string& bytes, const std::string& problem) {
    SCOPED_TRACE(problem);
    writeFile(dir.file("bad.bt"), bytes);
    try {
      tree.readBinary(dir.file("bad.bt"));
      ADD_FAILURE() << "no error";
    } catch (const MapFormatError& e) {
      EXPECT_NE(std::string(e.what()).find(dir.file("bad.bt")), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    }
    EXPECT_TRUE(tree == before);
    EXPECT_THROW(ClusteredNdtOcTree t(dir.file("bad.bt")), MapFormatError);
  };
  expectRejected(bt.substr(0, data + (bt.size() - data) / 2), "truncated .bt data");
  std::string more = bt;
  more.replace(more.find("size "), 5, "size 1");  // a count the data does not hold
  expectRejected(more, "the header says");
  std::string color = bt;
  color.replace(color.find("id OcTree"), 9, "id ColorOcTree");
  expectRejected(color, "octomap::ColorOcTree");
  // Seventeen levels of inner nodes: children below the finest level.
  std::string deep = bt.substr(0, data);
  for (int level = 0; level < 17; ++level) deep += std::string("\x03\x00", 2);
  expectRejected(deep, "below the finest level");
  expectRejected("# Octomap OcTree binary file\nid OcTree\nres 0.1\n", "no \"data\" line");
  EXPECT_THROW(tree.readBinary(dir.file("missing.bt")), FileError);

  // A stock .ot cut short, and another tree type's .ot.
  octomap::OcTree stock(geb079());
  ASSERT_TRUE(stock.write(dir.file("stock.ot")));
  const std::string ot = readFile(dir.file("stock.ot"));
  writeFile(dir.file("cut.ot"), ot.substr(0, ot.size() - 100));
  try {
    ClusteredNdtOcTree t(dir.file("cut.ot"));
    ADD_FAILURE() << "no error";
  } catch (const MapFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated octomap::OcTree data"), std::string::npos) << e.what();
  }
  octomap::ColorOcTree colored(0.2);
  colored.updateNode(octomap::point3d(1, 1, 1), true);
  ASSERT_TRUE(colored.write(dir.file("color.ot")));
  try {
    ClusteredNdtOcTree t(dir.file("color.ot"));
    ADD_FAILURE() << "no error";
  } catch (const MapFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("octomap::ColorOcTree"), std::string::npos) << e.what();
  }
}

// OctoMap's reader reads the data block of a non-empty tree only; the mode
// and settings of an empty map must come back all the same.
TEST(OctoMapFiles, EmptyMapsKeepModeAndSettingsThroughTheFactory) {
  test::TempDir dir;
  for (UpdateMode mode : {UpdateMode::OctoMap, UpdateMode::NdtOm, UpdateMode::ClusteredNdtOm}) {
    SCOPED_TRACE(toString(mode));
    ClusteredNdtOcTree empty(0.35);
    empty.setUpdateMode(mode);
    NdtSensorModel model = NdtSensorModel::kitti();
    model.eta = 0.31;
    empty.setSensorModel(model);
    ClusteringSettings clustering;
    clustering.instance_aware = true;
    empty.setClusteringSettings(clustering);
    empty.setProbHit(0.8);
    ASSERT_EQ(empty.size(), 0u);

    const std::string file = dir.file(std::string(toString(mode)) + ".ot");
    ASSERT_TRUE(empty.write(file));
    std::unique_ptr<octomap::AbstractOcTree> read(octomap::AbstractOcTree::read(file));
    auto* tree = dynamic_cast<ClusteredNdtOcTree*>(read.get());
    ASSERT_NE(tree, nullptr);
    EXPECT_EQ(tree->size(), 0u);
    EXPECT_EQ(tree->getUpdateMode(), mode);
    EXPECT_EQ(tree->getSensorModel().eta, 0.31);
    EXPECT_TRUE(*tree == empty);

    std::stringstream stream;
    ASSERT_TRUE(empty.write(stream));
    std::unique_ptr<octomap::AbstractOcTree> streamed(octomap::AbstractOcTree::read(stream));
    auto* again = dynamic_cast<ClusteredNdtOcTree*>(streamed.get());
    ASSERT_NE(again, nullptr);
    EXPECT_TRUE(*again == empty);
    EXPECT_TRUE(ClusteredNdtOcTree(file) == empty);
  }
}

// A non-empty map's header is AbstractOcTree::write's, byte for byte.
TEST(OctoMapFiles, TheHeaderOfANonEmptyMapIsOctoMapsOwn) {
  ClusteredNdtOcTree tree(0.4);
  tree.insertPointCloud(ring(3.0f, 0.0f), octomap::point3d(0, 0, 0));
  std::ostringstream ours, octomaps;
  tree.write(ours);
  static_cast<const octomap::AbstractOcTree&>(tree).write(octomaps);
  EXPECT_EQ(ours.str(), octomaps.str());
}

}  // namespace
}  // namespace cndt
