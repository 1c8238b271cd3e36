// The same scans give byte-identical maps for any thread count and on every
// run: cross-cell sums are integers, merges are ordered.

#include <gtest/gtest.h>

#include <sstream>

#include "SceneRunner.h"
#include "TempDir.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/io/KittiFormat.h"

namespace cndt {
namespace {

struct LabelledScan {
  octomap::Pointcloud points;
  std::vector<uint32_t> labels;
  octomap::point3d origin;
};

const std::vector<LabelledScan>& kittiScans() {
  static const std::vector<LabelledScan> scans = [] {
    std::vector<LabelledScan> out;
    for (int f = 0; f < 3; ++f) {
      char bin[128], lab[128];
      std::snprintf(bin, sizeof(bin), "semantickitti/sequences/00/velodyne/%06d.bin", f);
      std::snprintf(lab, sizeof(lab), "semantickitti/sequences/00/labels/%06d.label", f);
      LabelledScan s;
      const auto pts = io::readKittiBin(test::dataPath(bin));
      for (const auto& p : pts) s.points.push_back(p.x() + 0.7f * f, p.y(), p.z());
      s.labels = io::readKittiLabels(test::dataPath(lab), static_cast<long long>(pts.size()));
      s.origin = octomap::point3d(0.7f * f, 0, 0);
      out.push_back(std::move(s));
    }
    return out;
  }();
  return scans;
}

std::string buildAndWrite(UpdateMode mode, double res, unsigned threads) {
  ClusteredNdtOcTree tree(res);
  tree.setUpdateMode(mode);
  tree.setThreadCount(threads);
  for (int repeat = 0; repeat < 2; ++repeat)
    for (const auto& s : kittiScans()) tree.insertPointCloud(s.points, s.labels, s.origin);
  std::ostringstream out;
  tree.write(out);
  return out.str();
}

class Determinism : public ::testing::TestWithParam<UpdateMode> {};

TEST_P(Determinism, ByteIdenticalForAnyThreadCountAndRun) {
  for (double res : {0.6, 0.3}) {
    const std::string one = buildAndWrite(GetParam(), res, 1);
    EXPECT_EQ(one, buildAndWrite(GetParam(), res, 1)) << "two runs differ at " << res;
    EXPECT_EQ(one, buildAndWrite(GetParam(), res, 2)) << "2 threads differ at " << res;
    EXPECT_EQ(one, buildAndWrite(GetParam(), res, 3)) << "3 threads differ at " << res;
  }
}

std::string modeName(const ::testing::TestParamInfo<UpdateMode>& param) {
  return param.param == UpdateMode::NdtOm ? "NdtOm" : "ClusteredNdtOm";
}
INSTANTIATE_TEST_SUITE_P(Modes, Determinism,
                         ::testing::Values(UpdateMode::NdtOm, UpdateMode::ClusteredNdtOm), modeName);

TEST(Determinism, ClustersOnASceneAreThreadCountIndependent) {
  test::Scene scene;
  scene.boxes.push_back(test::carBox(12, 5, makeLabel(10, 1)));
  scene.boxes.push_back(test::carBox(16.6, 5, makeLabel(10, 2)));
  scene.boxes.push_back({Eigen::Vector3d(-10, 12, 0), Eigen::Vector3d(50, 12.5, 5), makeLabel(50, 0)});
  std::vector<std::string> bytes;
  for (unsigned threads : {1u, 2u, 4u}) {
    ClusteredNdtOcTree tree = test::makeMap(UpdateMode::ClusteredNdtOm, 0.3);
    tree.setThreadCount(threads);
    test::Scene s = scene;
    test::drive(s, test::lane(0, 30, 0, 2.0), {&tree}, test::hdl64(600), [&](size_t i) {
      s.boxes[0].present = i < 8;  // one car leaves half way
    });
    EXPECT_GT(tree.clusters().count(), 0u);
    std::ostringstream out;
    tree.write(out);
    bytes.push_back(out.str());
  }
  EXPECT_EQ(bytes[0], bytes[1]);
  EXPECT_EQ(bytes[0], bytes[2]);
}

}  // namespace
}  // namespace cndt
