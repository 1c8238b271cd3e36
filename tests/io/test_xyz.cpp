#include <gtest/gtest.h>
#include <bzlib.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "IoTestSupport.h"
#include "TempDir.h"
#include "cndt_octomap/io/Scan.h"
#include "cndt_octomap/io/XyzSource.h"

namespace cndt::io {
namespace {

namespace fs = std::filesystem;
using test::throwsInputError;

const std::string kScanBz2 = test::dataPath("octomap/scan.dat.bz2");

// Reference decompression with libbz2's low-level API, independent of the
// reader under test.
std::string bunzip(const std::string& compressed) {
  bz_stream s{};
  EXPECT_EQ(BZ2_bzDecompressInit(&s, 0, 0), BZ_OK);
  std::string out;
  char buffer[1 << 16];
  s.next_in = const_cast<char*>(compressed.data());
  s.avail_in = static_cast<unsigned>(compressed.size());
  int rc = BZ_OK;
  while (rc == BZ_OK) {
    s.next_out = buffer;
    s.avail_out = sizeof(buffer);
    rc = BZ2_bzDecompress(&s);
    out.append(buffer, sizeof(buffer) - s.avail_out);
  }
  EXPECT_EQ(rc, BZ_STREAM_END);
  BZ2_bzDecompressEnd(&s);
  return out;
}

TEST(XyzSource, ReadsRealBzip2Scan) {
  XyzSource source(kScanBz2);
  ASSERT_EQ(source.size(), 1u);
  EXPECT_FALSE(source.hasLabels());
  const Scan scan = source.read(0);
  ASSERT_EQ(scan.points.size(), 88206u);
  EXPECT_EQ(scan.skipped_nonfinite, 0u);
  EXPECT_EQ(scan.points[0], octomap::point3d(-0.0434742f, -4.82982f, 0.499645f));
  EXPECT_EQ(scan.points[88205], octomap::point3d(0.130896f, 3.58f, 0.432014f));
  EXPECT_EQ(scan.origin, octomap::point3d(0, 0, 0));
  EXPECT_TRUE(scan.T_world_sensor.matrix().isIdentity());
  EXPECT_NE(source.describe().find("bzip2"), std::string::npos);
}

TEST(XyzSource, PlainDatMatchesTheCompressedOne) {
  test::TempDir dir;
  test::writeFile(dir.file("scan.dat"), bunzip(test::readFile(kScanBz2)));
  const Scan plain = XyzSource(dir.file("scan.dat")).read(0);
  const Scan compressed = XyzSource(kScanBz2).read(0);
  ASSERT_EQ(plain.points.size(), 88206u);
  ASSERT_EQ(plain.points.size(), compressed.points.size());
  for (size_t i = 0; i < plain.points.size(); i += 997) EXPECT_EQ(plain.points[i], compressed.points[i]) << i;
  EXPECT_EQ(plain.points[88205], compressed.points[88205]);
}

TEST(XyzSource, TruncatedBzip2) {
  test::TempDir dir;
  const auto path = dir.file("scan.dat.bz2");
  test::copyPrefix(kScanBz2, path, fs::file_size(kScanBz2) * 2 / 3);
  EXPECT_TRUE(throwsInputError([&] { XyzSource(path).read(0); }, path, "truncated"));
}

std::string bzip(const std::string& text) {
  std::string out(text.size() + text.size() / 100 + 600, '\0');
  unsigned size = static_cast<unsigned>(out.size());
  EXPECT_EQ(BZ2_bzBuffToBuffCompress(out.data(), &size, const_cast<char*>(text.data()),
                                     static_cast<unsigned>(text.size()), 9, 0, 0),
            BZ_OK);
  out.resize(size);
  return out;
}

TEST(XyzSource, CorruptBzip2) {
  test::TempDir dir;
  const auto path = dir.file("scan.dat.bz2");
  // The stream's CRC sits in the last bytes: every point decodes, then the
  // check fails.
  std::string bytes = bzip("1 2 3\n4 5 6\n");
  ASSERT_EQ(XyzSource((test::writeFile(path, bytes), path)).read(0).points.size(), 2u);
  bytes[bytes.size() - 3] = static_cast<char>(bytes[bytes.size() - 3] ^ 0x10);
  test::writeFile(path, bytes);
  EXPECT_TRUE(throwsInputError([&] { XyzSource(path).read(0); }, path, "corrupt bzip2 data"));
  // A flipped byte inside a block of the real scan: whichever is noticed
  // first, garbage text or the block CRC, it is an InputError on that file.
  bytes = test::readFile(kScanBz2);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x5A);
  test::writeFile(path, bytes);
  EXPECT_TRUE(throwsInputError([&] { XyzSource(path).read(0); }, path, ""));
}

TEST(XyzSource, NotBzip2AndTrailingGarbage) {
  test::TempDir dir;
  const auto path = dir.file("scan.dat.bz2");
  test::writeFile(path, "1 2 3\n");
  EXPECT_TRUE(throwsInputError([&] { XyzSource(path).read(0); }, path, "is not bzip2 data"));
  // Bytes after a complete stream are ignored, as the bzip2 tool does.
  test::writeFile(path, bzip("1 2 3\n") + "garbage");
  EXPECT_EQ(XyzSource(path).read(0).points.size(), 1u);
}

TEST(XyzSource, ConcatenatedBzip2StreamsAreOneScan) {
  test::TempDir dir;
  const auto path = dir.file("twice.xyz.bz2");
  const std::string one = test::readFile(kScanBz2);
  test::writeFile(path, one + one);
  const Scan scan = XyzSource(path).read(0);
  ASSERT_EQ(scan.points.size(), 2u * 88206u);
  EXPECT_EQ(scan.points[88206], octomap::point3d(-0.0434742f, -4.82982f, 0.499645f));
}

TEST(XyzSource, CommentsExtraColumnsCrlfAndNonFinite) {
  test::TempDir dir;
  const auto path = dir.file("scan.txt");
  test::writeFile(path,
                   "# x y z intensity\r\n"
                   "1 2 3 0.5 extra\r\n"
                   "\r\n"
                   "  -4.5\t5e-1  +6   # trailing comment\n"
                   "nan 0 0\n"
                   "7,8,9\n"
                   "1 inf 2\n"
                   "10 11 12");  // no final newline
  const Scan scan = XyzSource(path).read(0);
  ASSERT_EQ(scan.points.size(), 4u);
  EXPECT_EQ(scan.skipped_nonfinite, 2u);
  EXPECT_EQ(scan.points[0], octomap::point3d(1, 2, 3));
  EXPECT_EQ(scan.points[1], octomap::point3d(-4.5f, 0.5f, 6));
  EXPECT_EQ(scan.points[2], octomap::point3d(7, 8, 9));
  EXPECT_EQ(scan.points[3], octomap::point3d(10, 11, 12));
}

TEST(XyzSource, MalformedLineNamesItsLine) {
  test::TempDir dir;
  const auto path = dir.file("scan.xyz");
  test::writeFile(path, "1 2 3\n4 5\n");
  EXPECT_TRUE(throwsInputError([&] { XyzSource(path).read(0); }, path, "line 2: expected \"x y z\""));
  test::writeFile(path, "1 2 3\n# c\n4 5 six\n");
  EXPECT_TRUE(throwsInputError([&] { XyzSource(path).read(0); }, path, "line 3: value \"six\" is not a number"));
}

TEST(XyzSource, EmptyAndBinaryFiles) {
  test::TempDir dir;
  const auto path = dir.file("scan.dat");
  test::writeFile(path, "# nothing here\n\n");
  EXPECT_TRUE(throwsInputError([&] { XyzSource(path).read(0); }, path, "contains no points"));
  test::writeFile(path, std::string(3 << 20, '\x01'));  // no newline for 3 MiB
  EXPECT_TRUE(throwsInputError([&] { XyzSource(path).read(0); }, path, "not a text log"));
}

TEST(XyzSource, MissingFile) {
  test::TempDir dir;
  EXPECT_TRUE(throwsInputError([&] { XyzSource s(dir.file("none.dat")); }, "none.dat", "does not exist"));
}

// Pose files read as points would give an empty or absurd map without a
// word: their lines have a signature no scan has.
TEST(XyzSource, KittiPoseFileIsRefusedAsAScan) {
  test::TempDir dir;
  const std::string path = dir.file("poses.txt");
  const double c = std::cos(0.3), s = std::sin(0.3);
  std::ostringstream text;
  text << "1 0 0 0 0 1 0 0 0 0 1 0\n" << c << " " << -s << " 0 4.5 " << s << " " << c << " 0 -2 0 0 1 0.1\n";
  test::writeFile(path, text.str());
  EXPECT_TRUE(throwsInputError([&] { XyzSource source(path); }, "poses.txt", "looks like a KITTI pose file"));
}

TEST(XyzSource, TumTrajectoryIsRefusedAsAScan) {
  test::TempDir dir;
  const std::string path = dir.file("odometry.txt");
  test::writeFile(path, "# time tx ty tz qx qy qz qw\n0.0 1 2 3 0 0 0 1\n0.1 1.1 2 3 0 0 0.0499792 0.9987503\n");
  EXPECT_TRUE(throwsInputError([&] { XyzSource source(path); }, "odometry.txt", "looks like a TUM trajectory"));
}

TEST(XyzSource, PointsWithTwelveOrEightColumnsAreStillPoints) {
  test::TempDir dir;
  // 12 columns whose 3x3 part is no rotation, and 8 whose last four are no
  // unit quaternion: points with extra fields.
  test::writeFile(dir.file("a.xyz"), "5 0 0 1 1 1 1 1 1 1 1 1\n0 5 0 1 1 1 1 1 1 1 1 1\n");
  test::writeFile(dir.file("b.xyz"), "5 0 0 9 9 9 9 9\n0 5 0 9 9 9 9 9\n");
  EXPECT_EQ(XyzSource(dir.file("a.xyz")).read(0).points.size(), 2u);
  EXPECT_EQ(XyzSource(dir.file("b.xyz")).read(0).points.size(), 2u);
  // One pose-like line among points decides nothing: the first lines must agree.
  test::writeFile(dir.file("c.xyz"), "1 0 0 0 0 1 0 0 0 0 1 0\n3 4 5\n");
  EXPECT_EQ(XyzSource(dir.file("c.xyz")).read(0).points.size(), 2u);
}

}  // namespace
}  // namespace cndt::io
