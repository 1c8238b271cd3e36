// The range limits of NdtSensorModel, applied by the tree in every mode.
// The library's defaults drop no point, as OcTree drops none;
// NdtSensorModel::kitti() drops the points closer than 2.5 m and takes
// 120 m as the maximum range, as `cndt map` does.

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <vector>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt {
namespace {

// A sphere of radius `r` around `origin`, as in OctoMap's own tests.
octomap::Pointcloud sphere(const octomap::point3d& origin, float r) {
  octomap::Pointcloud pc;
  for (int i = 0; i < 90; ++i)
    for (int j = 0; j < 45; ++j) {
      const double az = i * 4.0 * M_PI / 180.0, el = (j * 4.0 - 88.0) * M_PI / 180.0;
      pc.push_back(origin + octomap::point3d(static_cast<float>(r * std::cos(el) * std::cos(az)),
                                             static_cast<float>(r * std::cos(el) * std::sin(az)),
                                             static_cast<float>(r * std::sin(el))));
    }
  return pc;
}

size_t occupiedLeaves(const ClusteredNdtOcTree& tree) {
  size_t n = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) n += tree.isNodeOccupied(*it);
  return n;
}

void expectSameNodes(const ClusteredNdtOcTree& tree, const octomap::OcTree& reference) {
  ASSERT_EQ(tree.size(), reference.size());
  auto a = tree.begin_tree();
  for (auto b = reference.begin_tree(); b != reference.end_tree(); ++a, ++b) {
    ASSERT_EQ(a.getDepth(), b.getDepth());
    ASSERT_EQ(a.getKey(), b.getKey());
    ASSERT_EQ(a->getLogOdds(), b->getLogOdds());
  }
}

const UpdateMode kModes[] = {UpdateMode::OctoMap, UpdateMode::NdtOm, UpdateMode::ClusteredNdtOm};

TEST(RangeLimits, TheLibraryDefaultsKeepNearPointsInEveryMode) {
  const octomap::point3d origin(0.3f, -0.2f, 0.1f);
  const octomap::Pointcloud near = sphere(origin, 2.0f);
  const std::vector<uint32_t> labels(near.size(), makeLabel(50, 0));
  for (UpdateMode mode : kModes) {
    SCOPED_TRACE(toString(mode));
    for (bool labelled : {false, true}) {
      ClusteredNdtOcTree tree(0.1);
      tree.setUpdateMode(mode);
      if (labelled)
        tree.insertPointCloud(near, labels, origin);
      else
        tree.insertPointCloud(near, origin);
      EXPECT_EQ(tree.lastScanStats().points_used, near.size());
      EXPECT_EQ(tree.lastScanStats().points_skipped, 0u);
      EXPECT_GT(occupiedLeaves(tree), 500u);
      // The KITTI preset drops them all: nothing is hit.
      ClusteredNdtOcTree kitti(0.1);
      kitti.setUpdateMode(mode);
      kitti.setSensorModel(NdtSensorModel::kitti());
      if (labelled)
        kitti.insertPointCloud(near, labels, origin);
      else
        kitti.insertPointCloud(near, origin);
      EXPECT_EQ(kitti.lastScanStats().points_skipped, near.size());
      EXPECT_EQ(occupiedLeaves(kitti), 0u);
    }
  }
}

TEST(RangeLimits, OctoMapModeWithDefaultsIsOcTreeOnEveryPoint) {
  const octomap::point3d origin(0.0f, 0.0f, 0.0f);
  octomap::OcTree reference(0.1);
  ClusteredNdtOcTree tree(0.1);
  tree.setUpdateMode(UpdateMode::OctoMap);
  for (float r : {1.0f, 2.0f, 3.5f}) {
    reference.insertPointCloud(sphere(origin, r), origin);
    tree.insertPointCloud(sphere(origin, r), origin);
  }
  expectSameNodes(tree, reference);
}

// Inside the tree, OctoMap mode's limits are OcTree fed the points beyond
// the minimum range with the maximum range as its maxrange.
TEST(RangeLimits, OctoMapModeLimitsAreOcTreesMaxrangeOnThePointsKept) {
  const octomap::point3d origin(0.1f, 0.1f, 0.0f);
  octomap::Pointcloud scan;
  for (float r : {1.0f, 3.0f, 6.0f, 9.0f})
    for (const auto& p : sphere(origin, r)) scan.push_back(p);
  NdtSensorModel model;
  model.min_range_m = 2.5;
  model.max_range_m = 7.0;
  octomap::Pointcloud kept;
  for (const auto& p : scan)
    if ((p - origin).norm() >= 2.5f) kept.push_back(p);
  octomap::OcTree reference(0.2);
  reference.insertPointCloud(kept, origin, 7.0);
  ClusteredNdtOcTree tree(0.2);
  tree.setUpdateMode(UpdateMode::OctoMap);
  tree.setSensorModel(model);
  tree.insertPointCloud(scan, origin);
  expectSameNodes(tree, reference);
  const size_t per_sphere = scan.size() / 4;
  EXPECT_EQ(tree.lastScanStats().points_skipped, 2 * per_sphere);  // the 1 m and the 9 m sphere
  EXPECT_EQ(tree.lastScanStats().points_used, 2 * per_sphere);
  // A positive maxrange argument overrides the model's, as in the NDT modes.
  ClusteredNdtOcTree wide(0.2);
  wide.setUpdateMode(UpdateMode::OctoMap);
  wide.setSensorModel(model);
  wide.insertPointCloud(scan, origin, 20.0);
  EXPECT_EQ(wide.lastScanStats().points_skipped, per_sphere);
}

TEST(RangeLimits, PresetsAndValidation) {
  const NdtSensorModel library;
  EXPECT_EQ(library.min_range_m, 0.0);
  EXPECT_TRUE(std::isinf(library.max_range_m));
  EXPECT_NO_THROW(library.validate());
  const NdtSensorModel kitti = NdtSensorModel::kitti();
  EXPECT_EQ(kitti.min_range_m, 2.5);
  EXPECT_EQ(kitti.max_range_m, 120.0);
  EXPECT_EQ(kitti.eta, library.eta);  // only the ranges differ
  EXPECT_EQ(kitti.clamp_min_log_odds, library.clamp_min_log_odds);
  const NdtSensorModel paper = NdtSensorModel::paper();
  EXPECT_EQ(paper.min_range_m, 2.5);
  EXPECT_EQ(paper.max_range_m, 120.0);
  NdtSensorModel bad;
  bad.max_range_m = std::nan("");
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad.max_range_m = 0.0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace cndt
