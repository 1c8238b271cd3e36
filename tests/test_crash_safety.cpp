// A writer killed mid-way (fork, then SIGKILL at a random moment) never
// leaves a broken map: the file is the old map or the complete new one, and
// it loads.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "FileBytes.h"
#include "SceneRunner.h"
#include "TempDir.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt {
namespace {

using test::readFile;

ClusteredNdtOcTree mapOf(double x_end, double res) {
  test::Scene scene;
  scene.boxes.push_back(test::carBox(12, 5, makeLabel(10, 1)));
  scene.boxes.push_back({Eigen::Vector3d(-10, 12, 0), Eigen::Vector3d(50, 12.5, 5), makeLabel(50, 0)});
  ClusteredNdtOcTree tree = test::makeMap(UpdateMode::ClusteredNdtOm, res);
  test::drive(scene, test::lane(0, x_end, 0, 2.0), {&tree}, test::hdl64(900));
  return tree;
}

TEST(CrashSafety, AWriterKilledMidWayLeavesTheOldOrTheNewMapIntact) {
  test::TempDir dir;
  const std::string path = dir.file("map.ot");
  const ClusteredNdtOcTree old_map = mapOf(0, 0.4);
  ASSERT_TRUE(old_map.write(path));
  const std::string old_bytes = readFile(path);
  // A bigger map, whose writing takes long enough to be interrupted.
  const ClusteredNdtOcTree new_map = mapOf(30, 0.2);
  std::ostringstream expected;
  new_map.write(expected);
  const std::string new_bytes = expected.str();
  ASSERT_GT(new_bytes.size(), 2 * old_bytes.size());

  std::mt19937 rng(4);
  size_t killed_mid_write = 0;
  for (int round = 0; round < 12; ++round) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      for (;;) new_map.write(path);  // until killed
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(5, 120)(rng)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    const std::string bytes = readFile(path);
    ASSERT_TRUE(bytes == old_bytes || bytes == new_bytes) << "round " << round << ": a partial map";
    killed_mid_write += bytes == old_bytes;
    const ClusteredNdtOcTree loaded(path);  // loads, whichever it is
    EXPECT_TRUE(loaded == (bytes == old_bytes ? old_map : new_map));
    // Start every round from the old map again.
    ASSERT_TRUE(old_map.write(path));
  }
  // Most rounds kill the first write, before its rename.
  EXPECT_GT(killed_mid_write, 0u);
}

}  // namespace
}  // namespace cndt
