# The scene simulator: procedural streets with exact ground truth, a
# Velodyne HDL-64E-like LiDAR, SemanticKITTI sequences as output.
cndt_add_module(sim
  GroundTruth.cpp
  GroundTruthCsv.cpp
  Ground.cpp
  Lidar.cpp
  ObjectModels.cpp
  PoseError.cpp
  PresetLifelong.cpp
  PresetParkingLot.cpp
  PresetStreets.cpp
  RayCaster.cpp
  Scenario.cpp
  ScenarioWriter.cpp
  Scene.cpp
  Shape.cpp
  StreetBuilder.cpp
  StreetLayout.cpp
  Trajectory.cpp
)
target_link_libraries(cndt_octomap_sim PUBLIC cndt_octomap PRIVATE cndt_octomap_io)
