#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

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

// What a signal handler calls before ending the process: the file being
// written goes, a finished one stays.
TEST(AtomicFile, LiveTemporaryFilesCanBeRemovedFromInsideTheWrite) {
  test::TempDir dir;
  const auto done = dir.file("done.txt"), path = dir.file("map.ot");
  writeFileAtomically(done, [](std::ostream& os) { os << "finished"; });
  EXPECT_THROW(writeFileAtomically(path,
                                   [&](std::ostream& os) {
                                     os << "half";
                                     os.flush();
                                     EXPECT_EQ(filesIn(dir.path()), 2u);  // done.txt and the temporary
                                     removeLiveTemporaryFiles();
                                     EXPECT_EQ(filesIn(dir.path()), 1u);
                                     throw std::runtime_error("stop");
                                   }),
               std::runtime_error);
  EXPECT_EQ(readFile(done), "finished");
  EXPECT_FALSE(std::filesystem::exists(path));
  removeLiveTemporaryFiles();  // none live: nothing happens
  EXPECT_EQ(filesIn(dir.path()), 1u);
}

TEST(AtomicFile, StaleTemporariesAreThoseOfProcessesThatEnded) {
  test::TempDir dir;
  const auto path = dir.file("map.ot");
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // reaped: its PID names no process now
  const std::string gone = path + ".tmp." + std::to_string(child) + ".3";
  const std::string running = path + ".tmp." + std::to_string(getppid()) + ".0";
  const std::string mine = temporaryPathFor(path);
  for (const std::string& f : {gone, running, mine, path + ".tmp.x.0", path + ".tmp.12", dir.file("other.ot.tmp." +
                                std::to_string(child) + ".0")})
    std::ofstream(f) << "x";
  EXPECT_EQ(staleTemporaryPaths(path), std::vector<std::string>{gone});
  EXPECT_TRUE(staleTemporaryPaths(dir.file("none.ot")).empty());
}

}  // namespace
}  // namespace cndt
