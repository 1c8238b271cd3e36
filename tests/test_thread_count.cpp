// setThreadCount above the machine's cores: the map is the same, and the
// library prints nothing (TBB warns on stderr when an arena asks for more
// workers than it runs, so the tree's arena asks for no more than that).

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <thread>

#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt {
namespace {

octomap::Pointcloud ring(float r, float z) {
  octomap::Pointcloud pc;
  for (int i = 0; i < 2000; ++i) {
    const double a = i * 2.0 * M_PI / 2000.0;
    pc.push_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)), z);
  }
  return pc;
}

std::string mapBytes(unsigned first_threads, unsigned then_threads) {
  ClusteredNdtOcTree tree(0.5);
  tree.setThreadCount(first_threads);
  tree.insertPointCloud(ring(10.0f, 0.0f), octomap::point3d(0, 0, 0));
  tree.setThreadCount(then_threads);
  tree.insertPointCloud(ring(12.0f, 1.0f), octomap::point3d(0.5f, 0, 0));
  std::ostringstream out;
  tree.write(out);
  return out.str();
}

TEST(ThreadCount, MoreThreadsThanCoresPrintNothingAndChangeNothing) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::string reference = mapBytes(1, 1);
  // The first arena sets TBB's worker limit; a later, larger one is what
  // TBB would warn about.
  testing::internal::CaptureStderr();
  const std::string more = mapBytes(cores, cores + 1);
  const std::string many = mapBytes(2, 1000);
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed, "");
  EXPECT_EQ(more, reference);
  EXPECT_EQ(many, reference);
}

}  // namespace
}  // namespace cndt
