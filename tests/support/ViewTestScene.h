#pragma once
// Two small maps for the view module's tests: a street with two parked cars
// and a wall mapped once ("before"), and the same map updated with scans in
// which the second car has left ("after").

#include "SceneRunner.h"
#include "cndt_octomap/ClusteredNdtOcTree.h"

namespace cndt::test {

constexpr double kViewRes = 0.3;
inline const uint32_t kStayingCar = makeLabel(10, 1);
inline const uint32_t kLeavingCar = makeLabel(10, 2);

struct ViewMaps {
  ClusteredNdtOcTree before{kViewRes};
  ClusteredNdtOcTree after{kViewRes};
};

inline Scene viewScene(bool leaving_car_present) {
  Scene scene;
  scene.boxes.push_back(carBox(10, 4, kStayingCar));
  Box leaving = carBox(16, -4, kLeavingCar);
  leaving.present = leaving_car_present;
  scene.boxes.push_back(leaving);
  scene.boxes.push_back({Eigen::Vector3d(-5, 8, 0), Eigen::Vector3d(30, 8.6, 4), makeLabel(50, 0)});
  return scene;
}

inline const ViewMaps& viewMaps() {
  static const ViewMaps* maps = [] {
    auto* m = new ViewMaps{makeMap(UpdateMode::ClusteredNdtOm, kViewRes), makeMap(UpdateMode::ClusteredNdtOm, kViewRes)};
    LidarPattern lidar;  // 32 beams, -25 to +5 degrees
    lidar.azimuth_steps = 360;
    lidar.max_range = 25.0;
    drive(viewScene(true), lane(0, 24, 0, 6), {&m->before}, lidar);
    m->after = m->before;
    drive(viewScene(false), lane(24, 0, 0, 6), {&m->after}, lidar);
    return m;
  }();
  return *maps;
}

}  // namespace cndt::test
