// Every input that the fuzz targets once flagged (tests/corpus/fuzz_ot/)
// goes through both .ot read paths again: the native reader and OctoMap's
// factory. Each must load or fail with the typed error, and a map that
// loads must write back to an equal map, as in fuzz/fuzz_ot.cpp.
//
// oom-838fc2...: a corrupt ClusteredNdtOcTree file; the factory read of it
// failed cleanly, but every failed factory read leaks the empty tree that
// OctoMap's API hands over only on success, and that tree then held ~300 KB
// of scan scratch. libFuzzer's RSS limit tripped after a few thousand runs.
// Scratch is now allocated on the first insert, so the leaked shell is small.

#include <gtest/gtest.h>
#include <octomap/AbstractOcTree.h>

#include <malloc.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "FileBytes.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/Errors.h"

namespace cndt {
namespace {

using test::readFile;

TEST(FuzzRegressions, EveryOtFindingLoadsOrFailsWithTheTypedError) {
  const std::filesystem::path dir = std::filesystem::path(CNDT_SOURCE_DIR) / "tests/corpus/fuzz_ot";
  size_t inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string bytes = readFile(entry.path());
    SCOPED_TRACE(entry.path().filename().string());
    ++inputs;
    try {
      std::istringstream in(bytes);
      auto tree = readClusteredNdtOcTree(in, entry.path().string());
      std::ostringstream out;
      tree->write(out);
      std::istringstream again(out.str());
      EXPECT_TRUE(*readClusteredNdtOcTree(again, "rewritten") == *tree);
    } catch (const MapFormatError&) {
    }
    try {
      std::istringstream in(bytes);
      std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(in));
    } catch (const MapFormatError&) {
    }
  }
  EXPECT_GT(inputs, 0u);
}

std::string smallMap() {
  ClusteredNdtOcTree tree(0.5);
  octomap::Pointcloud points;
  for (int i = 0; i < 20; ++i) points.push_back(4.0f, 0.1f * static_cast<float>(i), 0.5f);
  tree.insertPointCloud(points, std::vector<uint32_t>(points.size(), 10u), octomap::point3d(0, 0, 0));
  std::ostringstream out;
  tree.write(out);
  return out.str();
}

std::string corrupted(std::string bytes) {
  bytes[bytes.size() - 10] ^= 0x5a;  // inside the node data: the checksum fails
  return bytes;
}

// OctoMap's factory loses the tree when its read throws; what it loses must
// be small (it was OcTreeBaseImpl's 600 KB ray buffer: 8 GB after 13 000
// failed reads in fuzz_ot).
TEST(FuzzRegressions, AFailedFactoryReadLosesLittleMemory) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "heap statistics are the sanitizer's under ASan";
#else
  const std::string bad = corrupted(smallMap());
  auto failedRead = [&] {
    std::istringstream in(bad);
    EXPECT_THROW(std::unique_ptr<octomap::AbstractOcTree>(octomap::AbstractOcTree::read(in)), MapFormatError);
  };
  failedRead();  // first-use allocations (the factory's registry, locale...)
  const size_t before = mallinfo2().uordblks;
  for (int i = 0; i < 100; ++i) failedRead();
  const size_t lost_per_read = (mallinfo2().uordblks - before) / 100;
  EXPECT_LT(lost_per_read, 16u * 1024u) << lost_per_read << " bytes lost per failed read";
#endif
}

// A shell whose read failed is still a whole tree: it reads a good map and
// takes OctoMap-mode scans (which need the ray buffer back).
TEST(FuzzRegressions, AFactoryShellWhoseReadFailedStillWorks) {
  const std::string good = smallMap();
  std::unique_ptr<octomap::AbstractOcTree> shell(octomap::AbstractOcTree::createTree("ClusteredNdtOcTree", 0.5));
  ASSERT_NE(shell, nullptr);
  auto* tree = dynamic_cast<ClusteredNdtOcTree*>(shell.get());
  ASSERT_NE(tree, nullptr);
  std::istringstream bad_in(corrupted(good).substr(good.find("data\n") + 5));
  EXPECT_THROW(tree->readData(bad_in), MapFormatError);
  std::istringstream good_in(good.substr(good.find("data\n") + 5));
  tree->readData(good_in);
  std::istringstream again(good);
  EXPECT_TRUE(*tree == *readClusteredNdtOcTree(again, "good"));
  tree->setUpdateMode(UpdateMode::OctoMap);
  octomap::Pointcloud points;
  points.push_back(3.0f, 1.0f, 0.5f);
  tree->insertPointCloud(points, octomap::point3d(0, 0, 0));
  EXPECT_NE(tree->search(3.0, 1.0, 0.5), nullptr);
}

}  // namespace
}  // namespace cndt
