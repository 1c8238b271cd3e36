// `cndt info`: the numbers it prints are the map's.

#include <gtest/gtest.h>

#include <map>
#include <regex>

#include "CliTestSupport.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::test {
namespace {

// OctoMap's own maps open too: occupancy only, in octomap mode.
TEST(CliInfo, DescribesAnOctoMapBinaryTree) {
  const std::string bt = dataPath("octomap/geb079.bt");
  const RunResult r = runCndt({"info", bt});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(fieldOf(r.out, "mode"), "octomap");
  EXPECT_EQ(fieldOf(r.out, "resolution"), "0.08 m");
  EXPECT_EQ(fieldOf(r.out, "scans inserted"), "0");
  EXPECT_EQ(fieldOf(r.out, "nodes"), std::to_string(ClusteredNdtOcTree(bt).size()));
  EXPECT_EQ(fieldOf(r.out, "cells with payload").rfind("0 ", 0), 0u) << r.out;
}

TEST(CliInfo, ReportsTheMapsNumbers) {
  TempDir dir;
  const RunResult m = runCndt({"map", kitti07(), "--pose", "identity", "--eta", "0.25", "--clamp-min", "-30",
                               "-o", dir.file("map.ot"), "-q"});
  ASSERT_EQ(m.exit_code, 0) << describe(m);
  const auto map = readClusteredNdtOcTree(dir.file("map.ot"));
  const RunResult r = runCndt({"info", dir.file("map.ot")});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const std::string& o = r.out;

  EXPECT_EQ(fieldOf(o, "resolution"), "0.6 m");
  EXPECT_EQ(fieldOf(o, "mode"), "c-ndt-om");
  EXPECT_EQ(fieldOf(o, "scans inserted"), "1");
  EXPECT_NE(fieldOf(o, "sensor model").find("eta 0.25"), std::string::npos) << o;
  EXPECT_NE(fieldOf(o, "sensor model").find("log-odds clamp [-30, 255]"), std::string::npos) << o;
  EXPECT_NE(fieldOf(o, "clustering").find("membership test beta-binomial"), std::string::npos) << o;
  EXPECT_EQ(fieldOf(o, "nodes"), std::to_string(map->size()));

  size_t occupied = 0, free_leaves = 0;
  std::map<uint16_t, size_t> per_class;
  for (auto it = map->begin_leafs(), end = map->end_leafs(); it != end; ++it) {
    if (map->isNodeOccupied(*it)) {
      ++occupied;
      ++per_class[it->getLabel()];
    } else {
      ++free_leaves;
    }
  }
  EXPECT_EQ(fieldOf(o, "leaves"), std::to_string(map->getNumLeafNodes()) + " (" + std::to_string(occupied) +
                                      " occupied, " + std::to_string(free_leaves) + " free)");
  EXPECT_EQ(fieldOf(o, "occupied cells").rfind(std::to_string(occupied) + " (", 0), 0u) << o;
  EXPECT_NE(fieldOf(o, "occupied cells").find(std::to_string(per_class[252]) + " of a moving class"),
            std::string::npos)
      << o;
  EXPECT_EQ(fieldOf(o, "cells with payload").rfind(std::to_string(map->payloadCellCount()), 0), 0u) << o;
  EXPECT_EQ(fieldOf(o, "clusters"), std::to_string(map->clusters().count()) + " (largest " +
                                        std::to_string(map->clusters().largestClusterSize()) + " cells)");
  EXPECT_NE(fieldOf(o, "memory").find("(" + std::to_string(map->memoryUsage()) + " bytes)"), std::string::npos);
  EXPECT_NE(fieldOf(o, "bounding box").find(" m ("), std::string::npos) << o;
  // One line per majority label of the occupied cells, with the table's names.
  for (const auto& [label, cells] : per_class) {
    const std::regex row("\\n\\s+" + std::to_string(label) + "\\s+[-a-z]+\\s+" + std::to_string(cells) + "\\n");
    EXPECT_TRUE(std::regex_search(o, row)) << "label " << label << " with " << cells << " cells\n" << o;
  }
  EXPECT_NE(o.find("moving-car"), std::string::npos);
}

TEST(CliInfo, OctoMapModeMap) {
  TempDir dir;
  const RunResult m = runCndt({"map", dataPath("octomap/spherical_scan.graph"), "--mode", "octomap",
                               "-o", dir.file("map.ot"), "-q"});
  ASSERT_EQ(m.exit_code, 0) << describe(m);
  const RunResult r = runCndt({"info", dir.file("map.ot")});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(fieldOf(r.out, "mode"), "octomap");
  EXPECT_NE(fieldOf(r.out, "octomap model").find("p_hit 0.7, p_miss 0.4"), std::string::npos) << r.out;
  EXPECT_EQ(fieldOf(r.out, "clusters"), "0 (largest 0 cells)");
}

}  // namespace
}  // namespace cndt::test
