# The core: node, tree, sensor models and cluster index. No file formats
# beyond OctoMap's own .ot streams, no PCL, no CLI.
add_library(cndt_octomap
  AtomicFile.cpp
  SemanticKittiLabels.cpp
)
add_library(cndt_octomap::cndt_octomap ALIAS cndt_octomap)
set_target_properties(cndt_octomap PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME cndt_octomap)
target_include_directories(cndt_octomap PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cndt_octomap PUBLIC octomap octomath Eigen3::Eigen PRIVATE TBB::tbb)
cndt_set_warnings(cndt_octomap)
install(TARGETS cndt_octomap EXPORT cndt_octomapTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
