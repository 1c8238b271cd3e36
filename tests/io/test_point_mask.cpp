// Per-point masks (fov_mask/ of kitti-raw-0005): the reader against the real
// files, their alignment with the scans' points, and malformed masks.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "IoTestSupport.h"
#include "TempDir.h"
#include "cndt_octomap/io/KittiFormat.h"
#include "cndt_octomap/io/KittiSequence.h"
#include "cndt_octomap/io/KittiTracks.h"
#include "cndt_octomap/io/PointMask.h"

namespace cndt::io {
namespace {

namespace fs = std::filesystem;
using test::throwsInputError;

const std::string kRaw = test::dataPath("kitti-raw-0005/sequences/00");

TEST(PointMask, RealMasksMatchTheirScansInSize) {
  ASSERT_EQ(findDefaultMaskFolder(kRaw), kRaw + "/fov_mask");
  size_t points = 0, inside = 0, frames = 0;
  for (const auto& entry : fs::directory_iterator(kRaw + "/velodyne")) {
    const std::string stem = entry.path().stem().string();
    const auto count = static_cast<long long>(fs::file_size(entry.path()) / 16);
    const auto mask = readPointMask(kRaw + "/fov_mask/" + stem + ".bin", count);
    ASSERT_EQ(static_cast<long long>(mask.size()), count) << stem;
    for (uint8_t m : mask) inside += m;
    points += mask.size();
    ++frames;
  }
  EXPECT_EQ(frames, 80u);
  const double share = static_cast<double>(inside) / static_cast<double>(points);
  EXPECT_GT(share, 0.12);  // the data's README: about 17 % of a scan
  EXPECT_LT(share, 0.22);
}

TEST(PointMask, ScansCarryTheirMaskAndItIsTheCameraView) {
  SourceOptions options;
  options.mask_folder = findDefaultMaskFolder(kRaw);
  const KittiSequence seq(kRaw, options);
  EXPECT_NE(seq.describe().find("masks from"), std::string::npos) << seq.describe();
  const Scan scan = seq.read(0);
  ASSERT_EQ(scan.mask.size(), scan.points.size());
  ASSERT_EQ(scan.labels.size(), scan.points.size());
  // The camera looks forward (+x of the LiDAR, the first pose is the
  // identity): masked points lie ahead. Annotated objects (labels other than
  // 0) lie inside the mask, but for the parts of boxes that reach out of view
  // (75 points of the cyclist in this frame).
  size_t ahead = 0, inside = 0, labelled_inside = 0, labelled_outside = 0;
  for (size_t i = 0; i < scan.points.size(); ++i) {
    if (scan.mask[i]) {
      ++inside;
      ahead += scan.points[i].x() > 0.0f;
      labelled_inside += scan.labels[i] != 0;
    } else {
      labelled_outside += scan.labels[i] != 0;
    }
  }
  EXPECT_EQ(inside, 20478u);
  EXPECT_EQ(ahead, inside);
  EXPECT_EQ(labelled_inside, 2210u);
  EXPECT_EQ(labelled_outside, 75u);
  EXPECT_TRUE(KittiSequence(kRaw).read(0).mask.empty());  // no mask unless asked for
}

struct MaskedSequence {
  test::TempDir dir;
  MaskedSequence() {
    fs::create_directory(dir.path() / "velodyne");
    fs::create_directory(dir.path() / "fov_mask");
    const float nan = std::numeric_limits<float>::quiet_NaN();
    writeKittiBin(dir.file("velodyne/000000.bin"),
                  {KittiPoint(1, 0, 0, 0), KittiPoint(nan, 0, 0, 0), KittiPoint(3, 0, 0, 0), KittiPoint(4, 0, 0, 0)});
  }
  void mask(const std::string& bytes) const { test::writeFile(dir.file("fov_mask/000000.bin"), bytes); }
  SourceOptions options() const {
    SourceOptions o;
    o.pose = SourceOptions::Pose::Identity;
    o.mask_folder = dir.file("fov_mask");
    return o;
  }
};

TEST(PointMask, NonFinitePointsTakeTheirMaskEntryWithThem) {
  const MaskedSequence s;
  s.mask(std::string("\x01\x01\x00\x01", 4));
  const Scan scan = KittiSequence(s.dir.path().string(), s.options()).read(0);
  ASSERT_EQ(scan.points.size(), 3u);
  EXPECT_EQ(scan.mask, (std::vector<uint8_t>{1, 0, 1}));
}

TEST(PointMask, MalformedMasksNameTheFile) {
  const MaskedSequence s;
  const std::string root = s.dir.path().string();
  s.mask(std::string("\x01\x00\x01", 3));
  EXPECT_TRUE(throwsInputError([&] { KittiSequence(root, s.options()).read(0); }, "fov_mask/000000.bin",
                               "holds 3 mask values but the scan has 4 points"));
  s.mask(std::string("\x01\x00\x02\x01", 4));
  EXPECT_TRUE(throwsInputError([&] { KittiSequence(root, s.options()).read(0); }, "fov_mask/000000.bin",
                               "value 2 at point 2 is not 0 or 1"));
  fs::remove(s.dir.file("fov_mask/000000.bin"));
  EXPECT_TRUE(throwsInputError([&] { KittiSequence(root, s.options()).read(0); }, "fov_mask/000000.bin", ""));
  SourceOptions missing = s.options();
  missing.mask_folder = s.dir.file("no_such_masks");
  EXPECT_TRUE(throwsInputError([&] { KittiSequence(root, missing); }, "no_such_masks", "is not a folder"));
  EXPECT_TRUE(throwsInputError([&] { openScanSource(test::dataPath("pcd"), s.options()); }, "pcd",
                               "SemanticKITTI sequence folders only"));
  EXPECT_EQ(findDefaultMaskFolder(test::dataPath("semantickitti/sequences/00")), "");
}

// tracks.csv beside the same sequence names its objects (instance = track id + 1).
TEST(TrackNames, RealTracksAndMalformedFiles) {
  const auto names = readTrackNames(kRaw + "/tracks.csv");
  ASSERT_EQ(names.size(), 4u);
  EXPECT_EQ(names.at(1), "Van (track 0)");
  EXPECT_EQ(names.at(2), "Cyclist (track 1)");
  EXPECT_EQ(names.at(4), "Van (track 3)");
  const test::TempDir dir;
  test::writeFile(dir.file("a.csv"), "id,type\n0,Van\n");
  EXPECT_TRUE(throwsInputError([&] { readTrackNames(dir.file("a.csv")); }, "a.csv", "lacks a track_id"));
  test::writeFile(dir.file("b.csv"), "track_id,kitti_type\nx,Van\n");
  EXPECT_TRUE(throwsInputError([&] { readTrackNames(dir.file("b.csv")); }, "b.csv", "line 2"));
}

}  // namespace
}  // namespace cndt::io
