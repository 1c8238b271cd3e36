# NDT-MCL localization on the maps (issue 7) and its score, the absolute
# trajectory error. Reads a ClusteredNdtOcTree by const reference and never
# writes to it; TBB (for the per-particle work) stays private.
add_library(cndt_octomap_localization
  Ate.cpp
  Gaussian.cpp
  MapGaussianGrid.cpp
  NdtMcl.cpp
  Odometry.cpp
  Pose2.cpp
  ScanCells.cpp
  TumTrajectory.cpp
)
add_library(cndt_octomap::localization ALIAS cndt_octomap_localization)
set_target_properties(cndt_octomap_localization PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME localization)
target_include_directories(cndt_octomap_localization PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cndt_octomap_localization PUBLIC cndt_octomap PRIVATE TBB::tbb)
cndt_set_warnings(cndt_octomap_localization)
install(TARGETS cndt_octomap_localization EXPORT cndt_octomapTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
