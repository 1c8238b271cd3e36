#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "IoTestSupport.h"
#include "TempDir.h"
#include "cndt_octomap/io/PcdSource.h"
#include "cndt_octomap/io/Scan.h"

namespace cndt::io {
namespace {

namespace fs = std::filesystem;
using test::appendRaw;
using test::throwsInputError;

const std::string kPcdA = test::dataPath("pcd/251370668.pcd");
const std::string kPcdB = test::dataPath("pcd/251371071.pcd");

std::string header(const std::string& fields, const std::string& size, const std::string& type, size_t points,
                   const std::string& data, const std::string& viewpoint = "0 0 0 1 0 0 0") {
  const size_t n = fields.empty() ? 0 : 1 + std::count(fields.begin(), fields.end(), ' ');
  std::string count;
  for (size_t i = 0; i < n; ++i) count += i ? " 1" : "1";
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size +
         "\nTYPE " + type + "\nCOUNT " + count + "\nWIDTH " + std::to_string(points) + "\nHEIGHT 1\nVIEWPOINT " +
         viewpoint + "\nPOINTS " + std::to_string(points) + "\nDATA " + data + "\n";
}

// 90 degrees about z, sensor at (1, 2, 3).
const char* const kViewpoint = "1 2 3 0.70710678118 0 0 0.70710678118";
const uint32_t kMovingCar = 252u | (7u << 16);

// --- real files --------------------------------------------------------------

TEST(PcdSource, ReadsRealBinaryScan) {
  PcdSource source(kPcdA);
  ASSERT_EQ(source.size(), 1u);
  EXPECT_FALSE(source.hasLabels());
  const Scan scan = source.read(0);
  ASSERT_EQ(scan.points.size(), 69088u);
  EXPECT_EQ(scan.skipped_nonfinite, 0u);
  EXPECT_TRUE(scan.labels.empty());
  EXPECT_EQ(scan.points[0], octomap::point3d(0.0031398916617035866f, 2.570034980773926f, -1.5241568088531494f));
  EXPECT_EQ(scan.points[69087], octomap::point3d(-0.004370204173028469f, 1.9261064529418945f, 0.3628981113433838f));
  EXPECT_EQ(scan.origin, octomap::point3d(0, 0, 0));  // VIEWPOINT 0 0 0 1 0 0 0
  EXPECT_TRUE(scan.T_world_sensor.matrix().isIdentity());
}

TEST(PcdSource, ReadsRealFolderInNameOrder) {
  const auto source = openScanSource(test::dataPath("pcd"));
  ASSERT_NE(dynamic_cast<PcdSource*>(source.get()), nullptr);
  ASSERT_EQ(source->size(), 2u);  // relative.txt is not a scan
  EXPECT_EQ(source->read(0).points.size(), 69088u);
  const Scan second = source->read(1);
  EXPECT_EQ(second.points.size(), 69792u);
  EXPECT_EQ(second.index, 1u);
  EXPECT_NE(second.source.find("251371071.pcd"), std::string::npos);
  EXPECT_EQ(second.points[0], octomap::point3d(0.004045109264552593f, 2.5751945972442627f, -1.5272173881530762f));
}

// --- layouts and fields written here -----------------------------------------

TEST(PcdSource, DynamicMapLayoutWithLabelsAndViewpoint) {
  test::TempDir dir;
  fs::create_directory(dir.path() / "pcd");
  const std::string labelled = header("x y z label", "4 4 4 4", "F F F U", 3, "ascii", kViewpoint) +
                               "1 2 3 40\nnan nan nan 0\n4.5 -5 6 " + std::to_string(kMovingCar) + "\n";
  test::writeFile((dir.path() / "pcd" / "000001.pcd").string(), labelled);
  test::writeFile((dir.path() / "pcd" / "000000.pcd").string(), labelled);
  const auto source = openScanSource(dir.path().string());
  ASSERT_EQ(source->size(), 2u);
  EXPECT_TRUE(source->hasLabels());
  const Scan scan = source->read(1);
  EXPECT_NE(scan.source.find("000001.pcd"), std::string::npos);
  ASSERT_EQ(scan.points.size(), 2u);
  EXPECT_EQ(scan.skipped_nonfinite, 1u);
  // World-frame points are taken as stored, whatever the viewpoint.
  EXPECT_EQ(scan.points[0], octomap::point3d(1, 2, 3));
  EXPECT_EQ(scan.points[1], octomap::point3d(4.5f, -5, 6));
  EXPECT_EQ(scan.labels, (std::vector<uint32_t>{40, kMovingCar}));
  EXPECT_EQ(scan.origin, octomap::point3d(1, 2, 3));
  const Eigen::Vector3d x_axis = scan.T_world_sensor.linear() * Eigen::Vector3d::UnitX();
  EXPECT_TRUE(x_axis.isApprox(Eigen::Vector3d::UnitY(), 1e-9));
}

TEST(PcdSource, BinaryWithLabelField) {
  test::TempDir dir;
  std::string bytes = header("x y z intensity label", "4 4 4 4 4", "F F F F U", 2, "binary");
  const float p[2][4] = {{1.25f, -2.5f, 3.75f, 0.5f}, {-7, 8, 9.5f, 1}};
  const uint32_t labels[2] = {kMovingCar, 50};
  for (int i = 0; i < 2; ++i) {
    for (float v : p[i]) appendRaw(bytes, v);
    appendRaw(bytes, labels[i]);
  }
  test::writeFile(dir.file("scan.pcd"), bytes);
  PcdSource source(dir.file("scan.pcd"));
  EXPECT_TRUE(source.hasLabels());
  const Scan scan = source.read(0);
  ASSERT_EQ(scan.points.size(), 2u);
  EXPECT_EQ(scan.points[0], octomap::point3d(1.25f, -2.5f, 3.75f));
  EXPECT_EQ(scan.points[1], octomap::point3d(-7, 8, 9.5f));
  EXPECT_EQ(scan.labels, (std::vector<uint32_t>{kMovingCar, 50}));

  SourceOptions no_labels;
  no_labels.use_labels = false;
  PcdSource unlabelled(dir.file("scan.pcd"), no_labels);
  EXPECT_FALSE(unlabelled.hasLabels());
  EXPECT_TRUE(unlabelled.read(0).labels.empty());
}

// binary_compressed: LZF data made of literal runs only (control byte = run
// length - 1, at most 32 bytes a run), fields stored one after another.
TEST(PcdSource, BinaryCompressedDoublePrecision) {
  test::TempDir dir;
  const double xyz[3][2] = {{1.5, -4.0}, {2.5, 5.0}, {3.5, 6.25}};  // x of both points, then y, then z
  std::string raw;
  for (const auto& field : xyz)
    for (double v : field) appendRaw(raw, v);
  std::string lzf;
  for (size_t i = 0; i < raw.size(); i += 32) {
    const size_t n = std::min<size_t>(32, raw.size() - i);
    lzf += static_cast<char>(n - 1);
    lzf += raw.substr(i, n);
  }
  std::string bytes = header("x y z", "8 8 8", "F F F", 2, "binary_compressed");
  appendRaw(bytes, static_cast<uint32_t>(lzf.size()));
  appendRaw(bytes, static_cast<uint32_t>(raw.size()));
  test::writeFile(dir.file("c.pcd"), bytes + lzf);
  const Scan scan = PcdSource(dir.file("c.pcd")).read(0);
  ASSERT_EQ(scan.points.size(), 2u);
  EXPECT_EQ(scan.points[0], octomap::point3d(1.5f, 2.5f, 3.5f));
  EXPECT_EQ(scan.points[1], octomap::point3d(-4.0f, 5.0f, 6.25f));

  // The same block claiming more points: PCL finds the LZF data too short...
  std::string lying = header("x y z", "8 8 8", "F F F", 100, "binary_compressed");
  appendRaw(lying, static_cast<uint32_t>(lzf.size()));
  appendRaw(lying, static_cast<uint32_t>(100 * 24));
  test::writeFile(dir.file("lying.pcd"), lying + lzf);
  EXPECT_TRUE(throwsInputError([&] { PcdSource(dir.file("lying.pcd")).read(0); }, "lying.pcd", "PCL could not read"));
  // ...and a claim no LZF block of that size can hold is refused before
  // anything is allocated.
  lying = header("x y z", "8 8 8", "F F F", 10000000, "binary_compressed");
  appendRaw(lying, static_cast<uint32_t>(lzf.size()));
  appendRaw(lying, static_cast<uint32_t>(10000000 * 24));
  test::writeFile(dir.file("lying.pcd"), lying + lzf);
  EXPECT_TRUE(throwsInputError([&] { PcdSource(dir.file("lying.pcd")).read(0); }, "lying.pcd",
                               "compressed bytes cannot hold"));
}

TEST(PcdSource, IdentityPoseIgnoresViewpoint) {
  test::TempDir dir;
  test::writeFile(dir.file("a.pcd"), header("x y z", "4 4 4", "F F F", 1, "ascii", kViewpoint) + "1 2 3\n");
  SourceOptions o;
  o.pose = SourceOptions::Pose::Identity;
  const Scan scan = PcdSource(dir.file("a.pcd"), o).read(0);
  EXPECT_EQ(scan.origin, octomap::point3d(0, 0, 0));
  EXPECT_EQ(scan.points[0], octomap::point3d(1, 2, 3));
}

// --- bad input ---------------------------------------------------------------

TEST(PcdSource, NoXyzFields) {
  test::TempDir dir;
  test::writeFile(dir.file("a.pcd"), header("a y z", "4 4 4", "F F F", 1, "ascii") + "1 2 3\n");
  EXPECT_TRUE(throwsInputError([&] { PcdSource(dir.file("a.pcd")).read(0); }, "a.pcd", "has no x/y/z fields"));
}

TEST(PcdSource, TruncatedBinary) {
  test::TempDir dir;
  const auto path = dir.file("cut.pcd");
  test::copyPrefix(kPcdA, path, fs::file_size(kPcdA) - 100);
  EXPECT_TRUE(throwsInputError([&] { PcdSource(path).read(0); }, path, "truncated: the header promises 69088 points"));
}

TEST(PcdSource, HugePointCountIsRefusedBeforeAllocating) {
  test::TempDir dir;
  std::string bytes = header("x y z", "4 4 4", "F F F", 1000000000, "binary");
  appendRaw(bytes, 1.0f);
  test::writeFile(dir.file("big.pcd"), bytes);
  EXPECT_TRUE(throwsInputError([&] { PcdSource(dir.file("big.pcd")).read(0); }, "big.pcd", "truncated"));
  test::writeFile(dir.file("big.pcd"), header("x y z", "4 4 4", "F F F", 1000000000, "ascii") + "1 2 3\n");
  EXPECT_TRUE(throwsInputError([&] { PcdSource(dir.file("big.pcd")).read(0); }, "big.pcd", "cannot hold them"));
}

TEST(PcdSource, AsciiWithMissingRows) {
  test::TempDir dir;
  test::writeFile(dir.file("a.pcd"), header("x y z", "4 4 4", "F F F", 3, "ascii") +
                                          "1.000000000000 2.000000000000 3.000000000000\n"
                                          "4.000000000000 5.000000000000 6.000000000000\n");
  EXPECT_TRUE(throwsInputError([&] { PcdSource(dir.file("a.pcd")).read(0); }, "a.pcd",
                               "truncated: 2 point rows, the header promises 3"));
  test::writeFile(dir.file("a.pcd"), header("x y z", "4 4 4", "F F F", 2, "ascii") + "1.0 2.0 3.0\n4.0 5.0\n");
  EXPECT_TRUE(throwsInputError([&] { PcdSource(dir.file("a.pcd")).read(0); }, "a.pcd",
                               "line 13: a point row with 2 values, the header's fields need 3"));
  test::writeFile(dir.file("a.pcd"), header("x y z", "4 4 4", "F F F", 2, "ascii") + "1.0 2.0 3.0\n4.0 5.0 six\n");
  EXPECT_TRUE(throwsInputError([&] { PcdSource(dir.file("a.pcd")).read(0); }, "a.pcd",
                               "line 13: value \"six\" is not a number"));
}

TEST(PcdSource, GarbageAndHeaderErrors) {
  test::TempDir dir;
  const auto path = dir.file("g.pcd");
  test::writeFile(path, std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR garbage", 25));
  EXPECT_TRUE(throwsInputError([&] { PcdSource(path).read(0); }, path, "is not a PCD file"));
  test::writeFile(path, "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\n");
  EXPECT_TRUE(throwsInputError([&] { PcdSource(path).read(0); }, path, "no DATA line"));
  test::writeFile(path, header("x y z", "4 4", "F F F", 1, "ascii") + "1 2 3\n");
  EXPECT_TRUE(throwsInputError([&] { PcdSource(path).read(0); }, path, "different numbers of fields"));
  test::writeFile(path, header("x y z", "4 4 4", "F F F", 0, "ascii"));
  EXPECT_TRUE(throwsInputError([&] { PcdSource(path).read(0); }, path, "contains no points"));
  test::writeFile(path, header("x y z", "4 4 4", "F F F", 1, "ascii", "0 0 0 1 0 0") + "1 2 3\n");
  EXPECT_TRUE(throwsInputError([&] { PcdSource(path).read(0); }, path, "VIEWPOINT expects 7 numbers"));
  test::writeFile(path, header("x y z", "4 4 4", "F F F", 1, "ascii", "0 0 0 0 0 0 0") + "1 2 3\n");
  EXPECT_TRUE(throwsInputError([&] { PcdSource(path).read(0); }, path, "VIEWPOINT is not a pose"));
}

TEST(PcdSource, LabelThatIsNotAnInteger) {
  test::TempDir dir;
  test::writeFile(dir.file("a.pcd"), header("x y z label", "4 4 4 4", "F F F F", 1, "ascii") + "1 2 3 -1\n");
  EXPECT_TRUE(throwsInputError([&] { PcdSource(dir.file("a.pcd")).read(0); }, "a.pcd", "label of point 0"));
}

// Every prefix of a valid file, binary or ascii, is an InputError: never a
// crash, never a short cloud. (Text cut inside its very last number reads as
// a shorter number, which no reader can tell, so those two prefixes are left
// out.)
TEST(PcdSource, EveryTruncationIsAnInputError) {
  test::TempDir dir;
  std::string binary = header("x y z label", "4 4 4 4", "F F F U", 2, "binary");
  for (float v : {1.0f, 2.0f, 3.0f}) appendRaw(binary, v);
  appendRaw(binary, uint32_t{40});
  for (float v : {4.0f, 5.0f, 6.0f}) appendRaw(binary, v);
  appendRaw(binary, uint32_t{50});
  const std::string ascii = header("x y z label", "4 4 4 4", "F F F U", 2, "ascii") + "1 2 3 40\n4 5 6 50\n";
  const auto path = dir.file("cut.pcd");
  for (const std::string* full : std::vector<const std::string*>{&binary, &ascii}) {
    test::writeFile(path, *full);
    EXPECT_EQ(PcdSource(path).read(0).points.size(), 2u);
    const size_t ends_in_text_number = full == &ascii ? 2 : 0;
    for (size_t n = 0; n + 1 + ends_in_text_number < full->size(); ++n) {
      test::writeFile(path, full->substr(0, n));
      EXPECT_TRUE(throwsInputError([&] { PcdSource(path).read(0); }, path, "")) << "prefix of " << n << " bytes";
    }
  }
}

TEST(PcdSource, MissingPathAndEmptyFolder) {
  test::TempDir dir;
  EXPECT_TRUE(throwsInputError([&] { PcdSource s(dir.file("none.pcd")); }, "none.pcd", "does not exist"));
  EXPECT_TRUE(throwsInputError([&] { PcdSource s(dir.path().string()); }, dir.path().string(), "holds no .pcd files"));
}

}  // namespace
}  // namespace cndt::io
