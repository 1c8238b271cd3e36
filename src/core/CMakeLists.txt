# The core: node, tree, sensor models and cluster index. No file formats
# beyond OctoMap's own .ot and .bt streams, no PCL, no CLI.
set(CNDT_CORE_SOURCES
  AtomicFile.cpp
  BinaryStream.cpp
  CellGaussian.cpp
  ClusterIndex.cpp
  ClusterUpdate.cpp
  ClusteredNdtOcTree.cpp
  ClusteredNdtOcTreeNode.cpp
  LabelHistogram.cpp
  LocalNdtGrid.cpp
  NdtCellPool.cpp
  Membership.cpp
  NdtMoments.cpp
  NdtUpdate.cpp
  OctoMapFormats.cpp
  OctoMapLabelledUpdate.cpp
  OctoMapHeader.cpp
  RangeLimits.cpp
  SemanticKittiLabels.cpp
  Settings.cpp
  TreeSerialization.cpp
)
# Compiled once; the library (and a static archive for the linking tests)
# are made of these objects.
add_library(cndt_octomap_objects OBJECT ${CNDT_CORE_SOURCES})
target_include_directories(cndt_octomap_objects PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(cndt_octomap_objects PUBLIC octomap octomath Eigen3::Eigen TBB::tbb)
cndt_set_warnings(cndt_octomap_objects)

add_library(cndt_octomap $<TARGET_OBJECTS:cndt_octomap_objects>)
add_library(cndt_octomap::cndt_octomap ALIAS cndt_octomap)
set_target_properties(cndt_octomap PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME cndt_octomap)
target_include_directories(cndt_octomap PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cndt_octomap PUBLIC octomap octomath Eigen3::Eigen PRIVATE TBB::tbb)
# Every consumer compiles a call to cndt::registerTreeTypes(), so that
# AbstractOcTree::read() knows the tree even where a static link or
# --as-needed would drop the library's own static initializer.
set(CNDT_REGISTER_SOURCE "${PROJECT_SOURCE_DIR}/cmake/cndt_octomap_register.cpp")
target_sources(cndt_octomap INTERFACE
  $<BUILD_INTERFACE:${CNDT_REGISTER_SOURCE}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_DATADIR}/cndt_octomap/cndt_octomap_register.cpp>)
install(FILES ${CNDT_REGISTER_SOURCE} DESTINATION ${CMAKE_INSTALL_DATADIR}/cndt_octomap)
cndt_set_warnings(cndt_octomap)
install(TARGETS cndt_octomap EXPORT cndt_octomapTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
