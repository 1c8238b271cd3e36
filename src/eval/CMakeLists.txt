# Evaluation: the paper's metrics (dynamic-cell density, point-wise SA/DA/AA)
# and what the paper could not measure (residual cells of departed objects
# per scan, false removal), plus runners that build a map of a sequence and
# measure it. Metrics read the map by const reference; nothing here prints.
if(NOT TARGET cndt_octomap_io OR NOT TARGET cndt_octomap_sim)
  message(STATUS "eval module not built: it needs the io and sim modules")
  return()
endif()
add_library(cndt_octomap_eval
  DynamicDensity.cpp
  Experiments.cpp
  Lifelong.cpp
  MapVariant.cpp
  PointAccuracy.cpp
  Spread.cpp
)
add_library(cndt_octomap::eval ALIAS cndt_octomap_eval)
set_target_properties(cndt_octomap_eval PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME eval)
target_include_directories(cndt_octomap_eval PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The lifelong metric reads the simulator's ground-truth records (public
# headers); the runners read logs through io (private).
target_link_libraries(cndt_octomap_eval PUBLIC cndt_octomap cndt_octomap_sim PRIVATE cndt_octomap_io TBB::tbb)
cndt_set_warnings(cndt_octomap_eval)
install(TARGETS cndt_octomap_eval EXPORT cndt_octomapTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
