#include "cndt_octomap/sim/GroundTruth.h"

#include <algorithm>
#include <cmath>

#include "cndt_octomap/SemanticKittiLabels.h"
#include "cndt_octomap/sim/Scenario.h"

namespace cndt::sim {
namespace {

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

BoxRecord boxRecord(long scan, const SceneObject& object, const Pose2& pose, const Scene& scene) {
  const ObjectBox box = objectBox(object, pose, scene);
  BoxRecord r;
  r.scan = scan;
  r.instance = object.instance;
  r.centre = box.centre;
  r.length = box.length;
  r.width = box.width;
  r.height = box.height;
  r.yaw = wrapAngle(box.yaw);
  return r;
}

}  // namespace

const char* motionName(ObjectMotion motion) { return motion == ObjectMotion::Moving ? "moving" : "static"; }

const char* statusName(ObjectStatus status) {
  switch (status) {
    case ObjectStatus::Static: return "static";
    case ObjectStatus::Moving: return "moving";
    case ObjectStatus::Left: return "left";
    case ObjectStatus::Arrived: return "arrived";
  }
  return "static";
}

bool BoxRecord::contains(const Eigen::Vector3d& p, double margin_m) const {
  ObjectBox box;
  box.centre = centre;
  box.length = length;
  box.width = width;
  box.height = height;
  box.yaw = yaw;
  return box.contains(p, margin_m);
}

const ObjectRecord* GroundTruth::findObject(uint16_t instance) const {
  const auto it = std::lower_bound(objects.begin(), objects.end(), instance,
                                   [](const ObjectRecord& r, uint16_t id) { return r.instance < id; });
  return it != objects.end() && it->instance == instance ? &*it : nullptr;
}

GroundTruth groundTruth(const Scenario& scenario, size_t traversal) {
  const Scene& scene = scenario.scene;
  const size_t scans = scenario.traversals.at(traversal).scans;
  std::vector<const SceneObject*> things;
  for (const auto& o : scene.objects)
    if (o.isThing()) things.push_back(&o);
  std::sort(things.begin(), things.end(),
            [](const SceneObject* a, const SceneObject* b) { return a->instance < b->instance; });

  GroundTruth truth;
  std::vector<BoxRecord> former;                     // scan -1 rows
  std::vector<std::vector<BoxRecord>> per_scan(scans);
  for (const SceneObject* o : things) {
    ObjectRecord rec;
    rec.instance = o->instance;
    rec.class_id = o->class_id;
    const SemanticLabel* label = findSemanticLabel(o->class_id);
    rec.class_name = label ? label->name : "unknown";
    const ObjectBox size = objectBox(*o, o->pose, scene);
    rec.length = size.length;
    rec.width = size.width;
    rec.height = size.height;

    if (o->isMoving()) {
      if (!o->presentIn(traversal)) continue;
      rec.motion = ObjectMotion::Moving;
      rec.status = ObjectStatus::Moving;
      for (size_t k = 0; k < scans; ++k) {
        const auto pose = o->poseAt(traversal, scanTime(scenario, k));
        if (!pose) continue;
        if (rec.first_scan < 0) rec.first_scan = static_cast<long>(k);
        rec.last_scan = static_cast<long>(k);
        per_scan[k].push_back(boxRecord(static_cast<long>(k), *o, *pose, scene));
      }
      if (rec.first_scan < 0) continue;  // between scans only: never observed
    } else {
      bool earlier_any = false, earlier_all = true;
      for (size_t j = 0; j < traversal; ++j) {
        earlier_any = earlier_any || o->presentIn(j);
        earlier_all = earlier_all && o->presentIn(j);
      }
      if (o->presentIn(traversal)) {
        rec.status = earlier_all ? ObjectStatus::Static : ObjectStatus::Arrived;
        if (scans == 0) continue;
        rec.first_scan = 0;
        rec.last_scan = static_cast<long>(scans) - 1;
        const BoxRecord box = boxRecord(0, *o, o->pose, scene);
        for (size_t k = 0; k < scans; ++k) {
          per_scan[k].push_back(box);
          per_scan[k].back().scan = static_cast<long>(k);
        }
      } else if (earlier_any) {
        rec.status = ObjectStatus::Left;
        former.push_back(boxRecord(-1, *o, o->pose, scene));
      } else {
        continue;  // arrives in a later traversal
      }
    }
    truth.objects.push_back(std::move(rec));
  }
  truth.boxes = std::move(former);
  for (auto& rows : per_scan) truth.boxes.insert(truth.boxes.end(), rows.begin(), rows.end());
  return truth;
}

}  // namespace cndt::sim
