# Readers and writers of the input logs (KITTI/SemanticKITTI, PCD, OctoMap
# ScanGraph and log2graph, plain x y z). PCL and libbz2 stay private: the
# public headers in include/cndt_octomap/io/ use only OctoMap and Eigen.
#
# VTK is an optional dependency of pcl_io that PCDReader does not need;
# Debian's VTK config also demands MPI for C, a language this project does
# not enable, and fails the generate step. Not looking for it avoids both
# (libpcl_io.so still finds its own VTK libraries at run time).
set(CMAKE_DISABLE_FIND_PACKAGE_VTK TRUE)
find_package(PCL 1.10 REQUIRED QUIET COMPONENTS common io)
find_package(BZip2 REQUIRED)

add_library(cndt_octomap_io
  Bzip2Reader.cpp
  FileAccess.cpp
  FolderListing.cpp
  KittiFormat.cpp
  KittiSequence.cpp
  LineReader.cpp
  Log2GraphSource.cpp
  PcdHeader.cpp
  PcdSource.cpp
  ScanAssembly.cpp
  ScanGraphSource.cpp
  ScanSource.cpp
  TextNumbers.cpp
  XyzSource.cpp
  # map export (ColorOcTree for octovis, PCD and PLY of the occupied cells)
  CellCloudExport.cpp
  ColorOcTreeExport.cpp
  MapColors.cpp
  PcdCellWriter.cpp
  PlyCellWriter.cpp
)
add_library(cndt_octomap::io ALIAS cndt_octomap_io)
set_target_properties(cndt_octomap_io PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME io)
target_include_directories(cndt_octomap_io PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# pcl_io for PCDReader, pcl_common for PCLPointCloud2; nothing else of PCL.
target_link_libraries(cndt_octomap_io PUBLIC cndt_octomap PRIVATE pcl_common pcl_io BZip2::BZip2)
cndt_set_warnings(cndt_octomap_io)
install(TARGETS cndt_octomap_io EXPORT cndt_octomapTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
