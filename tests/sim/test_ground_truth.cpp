// Ground truth: what each traversal's objects.csv and boxes.csv hold, and
// reading them back.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "TempDir.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/SemanticKittiLabels.h"
#include "cndt_octomap/sim/GroundTruth.h"
#include "cndt_octomap/sim/Scenario.h"

namespace cndt::sim {
namespace {

TEST(SimGroundTruth, TinyListsItsThingsAndTheirBoxes) {
  const Scenario sc = makeScenario("tiny", 2);
  const GroundTruth gt = groundTruth(sc, 0);
  size_t things = 0;
  for (const auto& o : sc.scene.objects) things += o.isThing() ? 1 : 0;
  ASSERT_EQ(gt.objects.size(), things);
  for (size_t i = 1; i < gt.objects.size(); ++i) EXPECT_LT(gt.objects[i - 1].instance, gt.objects[i].instance);
  for (const auto& o : gt.objects) {
    const SceneObject* object = sc.scene.findInstance(o.instance);
    ASSERT_NE(object, nullptr);
    EXPECT_EQ(o.class_id, object->class_id);
    EXPECT_EQ(o.class_name, findSemanticLabel(o.class_id)->name);
    EXPECT_EQ(o.motion == ObjectMotion::Moving, object->isMoving());
    EXPECT_EQ(o.status, object->isMoving() ? ObjectStatus::Moving : ObjectStatus::Static);
    EXPECT_EQ(o.first_scan, 0);
    EXPECT_EQ(o.last_scan, 9);
    if (o.class_id == 10) {  // the parked car: body and cabin of a 4.5 x 1.8 x 1.5 m car
      EXPECT_NEAR(o.length, 4.5, 1e-9);
      EXPECT_NEAR(o.width, 1.8, 1e-9);
      EXPECT_NEAR(o.height, 1.5, 1e-9);
    }
  }
  EXPECT_EQ(gt.boxes.size(), 10 * things);
  for (size_t i = 1; i < gt.boxes.size(); ++i)
    EXPECT_TRUE(gt.boxes[i - 1].scan < gt.boxes[i].scan ||
                (gt.boxes[i - 1].scan == gt.boxes[i].scan && gt.boxes[i - 1].instance < gt.boxes[i].instance));
  // The boxes hold their objects: a box of the moving car advances with it.
  for (const auto& b : gt.boxes) {
    const SceneObject* object = sc.scene.findInstance(b.instance);
    const Pose2 pose = *object->poseAt(0, scanTime(sc, static_cast<size_t>(b.scan)));
    EXPECT_TRUE(b.contains({pose.x, pose.y, b.centre.z()}));
    EXPECT_NEAR(b.centre.z(), 0.5 * b.height + sc.scene.groundHeight(pose.x, pose.y), 1e-9);
  }
}

TEST(SimGroundTruth, LaterTraversalsSayWhatLeftAndArrived) {
  const Scenario sc = makeScenario("lifelong", 3, 20);
  const GroundTruth first = groundTruth(sc, 0), later = groundTruth(sc, 1);
  for (const auto& o : first.objects)
    EXPECT_TRUE(o.status == ObjectStatus::Static || o.status == ObjectStatus::Moving) << o.instance;
  size_t left = 0, arrived = 0;
  for (const auto& o : later.objects) {
    const SceneObject* object = sc.scene.findInstance(o.instance);
    switch (o.status) {
      case ObjectStatus::Left:
        ++left;
        EXPECT_TRUE(object->presentIn(0));
        EXPECT_FALSE(object->presentIn(1));
        EXPECT_EQ(o.first_scan, -1);
        break;
      case ObjectStatus::Arrived:
        ++arrived;
        EXPECT_FALSE(object->presentIn(0));
        EXPECT_TRUE(object->presentIn(1));
        break;
      case ObjectStatus::Static:
        EXPECT_TRUE(object->presentIn(0) && object->presentIn(1));
        break;
      case ObjectStatus::Moving:
        EXPECT_TRUE(object->isMoving());
        break;
    }
  }
  EXPECT_GE(left, 2u);
  EXPECT_GE(arrived, 1u);
  size_t former = 0;
  for (const auto& b : later.boxes) former += b.scan == -1 ? 1 : 0;
  EXPECT_EQ(former, left);
  // Every parked thing of the first traversal is accounted for in the later
  // one (stayed or left); things that arrive later are not in the first.
  for (const auto& o : first.objects) {
    if (o.motion == ObjectMotion::Moving) continue;
    const ObjectRecord* then = later.findObject(o.instance);
    ASSERT_NE(then, nullptr) << o.instance;
    EXPECT_TRUE(then->status == ObjectStatus::Static || then->status == ObjectStatus::Left);
  }
  for (const auto& o : later.objects) {
    if (o.status == ObjectStatus::Arrived) {
      EXPECT_EQ(first.findObject(o.instance), nullptr);
    }
  }
}

void expectSame(const GroundTruth& a, const GroundTruth& b) {
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    const auto &x = a.objects[i], &y = b.objects[i];
    EXPECT_EQ(x.instance, y.instance);
    EXPECT_EQ(x.class_id, y.class_id);
    EXPECT_EQ(x.class_name, y.class_name);
    EXPECT_EQ(x.motion, y.motion);
    EXPECT_EQ(x.status, y.status);
    EXPECT_EQ(x.first_scan, y.first_scan);
    EXPECT_EQ(x.last_scan, y.last_scan);
    EXPECT_NEAR(x.length, y.length, 1e-4);
    EXPECT_NEAR(x.width, y.width, 1e-4);
    EXPECT_NEAR(x.height, y.height, 1e-4);
  }
  ASSERT_EQ(a.boxes.size(), b.boxes.size());
  for (size_t i = 0; i < a.boxes.size(); ++i) {
    const auto &x = a.boxes[i], &y = b.boxes[i];
    EXPECT_EQ(x.scan, y.scan);
    EXPECT_EQ(x.instance, y.instance);
    EXPECT_LT((x.centre - y.centre).norm(), 1e-4);
    EXPECT_NEAR(x.length, y.length, 1e-4);
    EXPECT_NEAR(x.yaw, y.yaw, 1e-6);
  }
}

TEST(SimGroundTruth, CsvRoundTrip) {
  const test::TempDir dir;
  const Scenario sc = makeScenario("lifelong", 5, 12);
  for (size_t t = 0; t < 2; ++t) {
    const GroundTruth gt = groundTruth(sc, t);
    const std::string seq = dir.file("seq" + std::to_string(t));
    std::filesystem::create_directory(seq);
    writeGroundTruth(gt, seq);
    expectSame(gt, readGroundTruth(seq));
  }
  // The header documents the columns.
  std::ifstream in(dir.file("seq1/objects.csv"));
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "instance,class_id,class_name,motion,status,first_scan,last_scan,length,width,height");
}

/// Writes `content` to dir/name.
void put(const test::TempDir& dir, const std::string& name, const std::string& content) {
  std::ofstream(dir.file(name), std::ios::binary) << content;
}

void expectInputError(const std::string& seq, const std::string& file, const std::string& fragment) {
  try {
    readGroundTruth(seq);
    FAIL() << "no exception for " << fragment;
  } catch (const InputError& e) {
    EXPECT_NE(e.path().find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(SimGroundTruth, BadFilesAreNamedInTheError) {
  const test::TempDir dir;
  const std::string seq = dir.path().string();
  const std::string objects_header =
      "instance,class_id,class_name,motion,status,first_scan,last_scan,length,width,height\n";
  const std::string boxes_header = "scan,instance,cx,cy,cz,length,width,height,yaw\n";
  expectInputError(seq, "objects.csv", "cannot open");
  put(dir, "objects.csv", "id,class\n");
  expectInputError(seq, "objects.csv", "line 1");
  put(dir, "objects.csv", objects_header + "1,10,car,static,static,0,9,4.5,1.8\n");
  expectInputError(seq, "objects.csv", "line 2");
  put(dir, "objects.csv", objects_header + "1,10,car,parked,static,0,9,4.5,1.8,1.5\n");
  expectInputError(seq, "objects.csv", "motion");
  put(dir, "objects.csv", objects_header + "1,10,car,static,static,0,9,4.5,wide,1.5\n");
  expectInputError(seq, "objects.csv", "width");
  put(dir, "objects.csv", objects_header + "1,10,car,static,static,0,9,4.5,1.8,1.5\n");
  expectInputError(seq, "boxes.csv", "cannot open");
  put(dir, "boxes.csv", boxes_header + "0,2,1,2,0.75,4.5,1.8,1.5,0\n");
  expectInputError(seq, "boxes.csv", "instance 2");
  put(dir, "boxes.csv", boxes_header + "0,1,1,2,nan,4.5,1.8,1.5,0\n");
  expectInputError(seq, "boxes.csv", "cz");
  put(dir, "boxes.csv", boxes_header + "-1,1,1,2,0.75,4.5,1.8,1.5,0\r\n0,1,1,2,0.75,4.5,1.8,1.5,0.1\n");
  const GroundTruth gt = readGroundTruth(seq);
  ASSERT_EQ(gt.boxes.size(), 2u);
  EXPECT_EQ(gt.boxes[0].scan, -1);
  EXPECT_DOUBLE_EQ(gt.boxes[1].yaw, 0.1);
}

}  // namespace
}  // namespace cndt::sim
