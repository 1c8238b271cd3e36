// Dynamic-cell density (paper Tables I-II) on hand-made maps.
#include <gtest/gtest.h>

#include "EvalTestSupport.h"
#include "cndt_octomap/eval/DynamicDensity.h"

namespace cndt::test {
namespace {

ClusteredNdtOcTree mapWithCells(int moving, int parked, int road) {
  ClusteredNdtOcTree map(0.5);
  std::vector<LabelledCell> cells;
  // One cell each, 2 m apart on a line at the ground.
  float x = 5.0f;
  for (int i = 0; i < moving; ++i, x += 2.0f) cells.push_back({{x, 0.25f, 0.25f}, makeLabel(252, 7)});
  for (int i = 0; i < parked; ++i, x += 2.0f) cells.push_back({{x, 0.25f, 0.25f}, makeLabel(10, 3)});
  for (int i = 0; i < road; ++i, x += 2.0f) cells.push_back({{x, 0.25f, 0.25f}, makeLabel(40, 0)});
  addCells(map, cells);
  return map;
}

TEST(DynamicDensity, ThreeMovingCellsInTenScansIsPointThree) {
  const ClusteredNdtOcTree map = mapWithCells(3, 2, 4);
  const eval::DensityResult r = eval::dynamicCellDensity(map, 10);
  EXPECT_EQ(r.dynamic_cells, 3u);
  EXPECT_EQ(r.occupied_cells, 9u);
  EXPECT_EQ(r.scans, 10u);
  EXPECT_DOUBLE_EQ(r.density(), 0.3);
}

TEST(DynamicDensity, EveryMovingClassCountsAndNoOther) {
  ClusteredNdtOcTree map(0.5);
  std::vector<LabelledCell> cells;
  float x = 5.0f;
  for (uint16_t cls : {251, 252, 253, 254, 255, 256, 257, 258, 259, 260}) {
    cells.push_back({{x, 0.25f, 0.25f}, makeLabel(cls, 0)});
    x += 2.0f;
  }
  addCells(map, cells);
  EXPECT_EQ(eval::dynamicCellDensity(map, 1).dynamic_cells, 8u);  // 252..259
}

TEST(DynamicDensity, FreeCellsDoNotCountEvenWithAMovingLabel) {
  ClusteredNdtOcTree map = mapWithCells(3, 0, 0);
  freeCell(map, {5.25f, 0.25f, 0.25f});  // the payload stays, occupancy goes
  const eval::DensityResult r = eval::dynamicCellDensity(map, 4);
  EXPECT_EQ(r.dynamic_cells, 2u);
  EXPECT_DOUBLE_EQ(r.density(), 0.5);
}

TEST(DynamicDensity, MajorityLabelDecides) {
  ClusteredNdtOcTree map(0.5);
  const octomap::point3d p(5.1f, 0.1f, 0.1f);
  // Three moving-car points and one road point in the same cell: dynamic.
  addCells(map, {{p, makeLabel(252, 1)}, {p, makeLabel(252, 1)}, {p, makeLabel(252, 1)}, {p, makeLabel(40, 0)}});
  EXPECT_EQ(eval::dynamicCellDensity(map, 1).dynamic_cells, 1u);
  // Five more road points: the majority is road now.
  addCells(map, std::vector<LabelledCell>(5, LabelledCell{p, makeLabel(40, 0)}));
  EXPECT_EQ(eval::dynamicCellDensity(map, 2).dynamic_cells, 0u);
}

TEST(DynamicDensity, UnlabelledOccupiedCellsAndZeroScans) {
  ClusteredNdtOcTree map(0.5);
  map.updateNode(octomap::point3d(1.0f, 1.0f, 1.0f), true);  // OcTree's own call: no labels
  const eval::DensityResult r = eval::dynamicCellDensity(map, 0);
  EXPECT_EQ(r.occupied_cells, 1u);
  EXPECT_EQ(r.dynamic_cells, 0u);
  EXPECT_DOUBLE_EQ(r.density(), 0.0);
}

}  // namespace
}  // namespace cndt::test
