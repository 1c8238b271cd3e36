# The scene simulator: procedural streets with exact ground truth, a
# Velodyne HDL-64E-like LiDAR, SemanticKITTI sequences as output.
add_library(cndt_octomap_sim
  GroundTruth.cpp
  GroundTruthCsv.cpp
  Ground.cpp
  Lidar.cpp
  ObjectModels.cpp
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
add_library(cndt_octomap::sim ALIAS cndt_octomap_sim)
set_target_properties(cndt_octomap_sim PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME sim)
target_include_directories(cndt_octomap_sim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cndt_octomap_sim PUBLIC cndt_octomap PRIVATE cndt_octomap_io)
cndt_set_warnings(cndt_octomap_sim)
install(TARGETS cndt_octomap_sim EXPORT cndt_octomapTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
