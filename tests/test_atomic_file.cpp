#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "FileBytes.h"
#include "TempDir.h"
#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/Errors.h"

namespace cndt {
namespace {

using test::readFile;

size_t filesIn(const std::filesystem::path& dir) {
  return static_cast<size_t>(std::distance(std::filesystem::directory_iterator(dir),
                                           std::filesystem::directory_iterator()));
}

TEST(AtomicFile, WritesAndReplaces) {
  test::TempDir dir;
  const auto path = dir.file("a.txt");
  writeFileAtomically(path, [](std::ostream& os) { os << "first"; });
  EXPECT_EQ(readFile(path), "first");
  writeFileAtomically(path, [](std::ostream& os) { os << "second"; });
  EXPECT_EQ(readFile(path), "second");
  EXPECT_EQ(filesIn(dir.path()), 1u);  // no temporary left behind
}

TEST(AtomicFile, FailedWriterLeavesOldFileAndNoTemporary) {
  test::TempDir dir;
  const auto path = dir.file("map.ot");
  writeFileAtomically(path, [](std::ostream& os) { os << "good map"; });
  EXPECT_THROW(writeFileAtomically(path,
                                   [](std::ostream& os) {
                                     os << "half a ma";
                                     throw std::runtime_error("interrupted");
                                   }),
               std::runtime_error);
  EXPECT_EQ(readFile(path), "good map");
  EXPECT_EQ(filesIn(dir.path()), 1u);
}

TEST(AtomicFile, MissingFolderIsAFileErrorNamingThePath) {
  test::TempDir dir;
  const auto path = dir.file("no/such/folder/map.ot");
  try {
    writeFileAtomically(path, [](std::ostream& os) { os << "x"; });
    FAIL() << "expected FileError";
  } catch (const FileError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

}  // namespace
}  // namespace cndt
