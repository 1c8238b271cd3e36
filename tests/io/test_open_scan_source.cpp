#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "IoTestSupport.h"
#include "TempDir.h"
#include "cndt_octomap/io/KittiSequence.h"
#include "cndt_octomap/io/Log2GraphSource.h"
#include "cndt_octomap/io/PcdSource.h"
#include "cndt_octomap/io/Scan.h"
#include "cndt_octomap/io/ScanGraphSource.h"
#include "cndt_octomap/io/XyzSource.h"

namespace cndt::io {
namespace {

namespace fs = std::filesystem;
using test::throwsInputError;

SourceOptions identityPoses() {
  SourceOptions o;
  o.pose = SourceOptions::Pose::Identity;
  return o;
}

template <typename T>
bool opensAs(const std::string& path, const SourceOptions& options = {}) {
  return dynamic_cast<T*>(openScanSource(path, options).get()) != nullptr;
}

TEST(OpenScanSource, DetectsEachKindOfRealLog) {
  EXPECT_TRUE(opensAs<KittiSequence>(test::dataPath("semantickitti/sequences/00"), identityPoses()));
  EXPECT_TRUE(opensAs<PcdSource>(test::dataPath("pcd")));
  EXPECT_TRUE(opensAs<PcdSource>(test::dataPath("pcd/251370668.pcd")));
  EXPECT_TRUE(opensAs<ScanGraphSource>(test::dataPath("octomap/spherical_scan.graph")));
  EXPECT_TRUE(opensAs<XyzSource>(test::dataPath("octomap/scan.dat.bz2")));
}

TEST(OpenScanSource, DetectsTextKindsByContent) {
  test::TempDir dir;
  test::writeFile(dir.file("points.txt"), "1 2 3\n");
  test::writeFile(dir.file("log.txt"), "# log\nNODE 0 0 0 0 0 0\n1 2 3\n");
  test::writeFile(dir.file("log.anything"), "NODE 0 0 0 0 0 0\n1 2 3\n");
  test::writeFile(dir.file("POINTS.XYZ"), "1 2 3\n");
  EXPECT_TRUE(opensAs<XyzSource>(dir.file("points.txt")));
  EXPECT_TRUE(opensAs<Log2GraphSource>(dir.file("log.txt")));
  EXPECT_TRUE(opensAs<Log2GraphSource>(dir.file("log.anything")));
  EXPECT_TRUE(opensAs<XyzSource>(dir.file("POINTS.XYZ")));
}

TEST(OpenScanSource, FolderWithPcdSubfolder) {
  test::TempDir dir;
  fs::create_directory(dir.path() / "pcd");
  fs::copy_file(test::dataPath("pcd/251370668.pcd"), dir.path() / "pcd" / "000000.pcd");
  const auto source = openScanSource(dir.path().string());
  ASSERT_NE(dynamic_cast<PcdSource*>(source.get()), nullptr);
  EXPECT_EQ(source->read(0).points.size(), 69088u);
}

TEST(OpenScanSource, MissingPathListsAcceptedKinds) {
  test::TempDir dir;
  const auto path = dir.file("nothing-here");
  EXPECT_TRUE(throwsInputError([&] { openScanSource(path); }, path, "does not exist; accepted: a SemanticKITTI"));
}

TEST(OpenScanSource, UnknownKindsListAcceptedKinds) {
  test::TempDir dir;
  test::writeFile(dir.file("scan.las"), "1 2 3\n");
  EXPECT_TRUE(throwsInputError([&] { openScanSource(dir.file("scan.las")); }, "scan.las",
                               "unknown kind of scan log; accepted:"));
  fs::create_directory(dir.path() / "empty");
  EXPECT_TRUE(throwsInputError([&] { openScanSource((dir.path() / "empty").string()); }, "empty",
                               "no velodyne/, no pcd/ and no .pcd files; accepted:"));
}

TEST(OpenScanSource, DataSetFolderPointsAtItsSequences) {
  EXPECT_TRUE(throwsInputError([] { openScanSource(test::dataPath("semantickitti")); }, "semantickitti",
                               "give one sequence folder"));
}

TEST(OpenScanSource, UnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads any file";
  test::TempDir dir;
  const auto path = dir.file("scan.dat");
  test::writeFile(path, "1 2 3\n");
  fs::permissions(path, fs::perms::none);
  EXPECT_TRUE(throwsInputError([&] { openScanSource(path); }, path, "cannot be opened for reading"));
  EXPECT_TRUE(throwsInputError([&] { openScanSource(path); }, path, "; accepted: a SemanticKITTI"));
}

}  // namespace
}  // namespace cndt::io
