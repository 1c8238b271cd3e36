// Lifelong safety: `cndt map --update old.ot -o old.ot` killed at any point
// leaves a map that loads -- the old one or the finished new one.

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <thread>

#include "CliTestSupport.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::test {
namespace {

TEST(CliCrashSafety, UpdateInPlaceKilledAtAnyPointLeavesALoadableMap) {
  TempDir dir;
  const std::string map = dir.file("old.ot");
  const RunResult first = runCndt({"map", kitti00(), "--pose", "identity", "--frames", "0:0",
                                   "--resolution", "0.4", "--quiet", "-o", map});
  ASSERT_EQ(first.exit_code, 0) << describe(first);
  const std::string old_bytes = readFile(map);
  std::mt19937 rng(11);
  size_t interrupted = 0;
  for (int round = 0; round < 8; ++round) {
    std::vector<std::string> args = {CNDT_EXE, "map", kitti00(), "--pose", "identity", "--frames", "1:5",
                                     "--update", map, "--quiet", "-o", map};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, CNDT_EXE, &actions, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(10, 1500)(rng)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    interrupted += WIFSIGNALED(status);
    // Whatever the moment, the file is a whole map.
    ClusteredNdtOcTree loaded(map);
    EXPECT_GT(loaded.size(), 0u) << "round " << round;
    const std::string bytes = readFile(map);
    if (bytes != old_bytes) {
      EXPECT_GE(loaded.scanCount(), 6u);  // the finished update
    }
    writeFile(map, old_bytes);
  }
  EXPECT_GT(interrupted, 0u);
}

}  // namespace
}  // namespace cndt::test
