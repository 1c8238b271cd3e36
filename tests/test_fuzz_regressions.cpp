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

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/Errors.h"

namespace cndt {
namespace {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(FuzzRegressions, EveryOtFindingLoadsOrFailsWithTheTypedError) {
  const std::filesystem::path dir = std::filesystem::path(CNDT_SOURCE_DIR) / "tests/corpus/fuzz_ot";
  size_t inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string bytes = slurp(entry.path());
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

}  // namespace
}  // namespace cndt
