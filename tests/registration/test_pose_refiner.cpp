// Pose refinement on the real drive kitti-raw-0005, whose visual-SLAM poses
// drift against the LiDAR by centimetres a scan.

#include <gtest/gtest.h>

#include <sstream>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/io/Scan.h"
#include "cndt_octomap/registration/PoseRefiner.h"

namespace cndt::registration {
namespace {

const char* const kDrive = CNDT_DATA_DIR "/kitti-raw-0005/sequences/00";

struct Refined {
  std::string map_bytes;
  std::vector<Eigen::Isometry3d> corrections;
  size_t accepted = 0;
};

Refined mapWithRefinement(size_t scans, unsigned threads) {
  io::SourceOptions options;
  options.use_labels = false;
  const auto source = io::openScanSource(kDrive, options);
  ClusteredNdtOcTree map(0.6);
  map.setUpdateMode(UpdateMode::NdtOm);
  map.setSensorModel(NdtSensorModel::kitti());
  map.setThreadCount(threads);
  PoseRefiner refiner(ScanMatchSettings::forMap(map));
  Refined out;
  for (size_t i = 0; i < scans; ++i) {
    io::Scan scan = source->read(i);
    const ScanCorrection c = refiner.refine(map, scan.points, scan.origin, scan.T_world_sensor);
    out.corrections.push_back(c.correction);
    out.accepted += c.match.accepted;
    map.insertPointCloud(scan.points, scan.origin);
  }
  std::ostringstream bytes;
  map.write(bytes);
  out.map_bytes = bytes.str();
  return out;
}

TEST(PoseRefiner, CorrectsTheRealDriveByCentimetresAScan) {
  const Refined r = mapWithRefinement(8, 2);
  // The first scan has no map to match; every later one registers.
  EXPECT_EQ(r.accepted, r.corrections.size() - 1);
  EXPECT_TRUE(r.corrections.front().matrix() == Eigen::Isometry3d::Identity().matrix());
  for (size_t i = 1; i < r.corrections.size(); ++i) {
    const Eigen::Isometry3d step = r.corrections[i] * r.corrections[i - 1].inverse();
    // The poses are good to a few cm between neighbours: steps stay small...
    EXPECT_LT(step.translation().norm(), 0.15) << "scan " << i;
    EXPECT_LT(Eigen::AngleAxisd(step.linear()).angle(), 0.01) << "scan " << i;
  }
  // ...but they are not zero: the drive's poses do need correcting.
  EXPECT_GT(r.corrections.back().translation().norm(), 0.005);
}

TEST(PoseRefiner, MapsAreTheSameForAnyThreadCount) {
  const Refined one = mapWithRefinement(4, 1);
  const Refined two = mapWithRefinement(4, 2);
  ASSERT_EQ(one.corrections.size(), two.corrections.size());
  for (size_t i = 0; i < one.corrections.size(); ++i)
    EXPECT_TRUE(one.corrections[i].matrix() == two.corrections[i].matrix()) << "scan " << i;
  EXPECT_TRUE(one.map_bytes == two.map_bytes);
}

}  // namespace
}  // namespace cndt::registration
