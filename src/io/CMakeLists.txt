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

cndt_add_module(io
  Bzip2Reader.cpp
  FileAccess.cpp
  FolderListing.cpp
  KittiFormat.cpp
  KittiSequence.cpp
  KittiTracks.cpp
  LineReader.cpp
  Log2GraphSource.cpp
  PcdFields.cpp
  PcdHeader.cpp
  PcdSource.cpp
  PointCloudPcd.cpp
  PointMask.cpp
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
  # the 2D occupancy grid for navigation stacks (map_server's PGM + YAML)
  OccupancyGrid.cpp
  MapServerWriter.cpp
)
# pcl_io for PCDReader, pcl_common for PCLPointCloud2; nothing else of PCL.
target_link_libraries(cndt_octomap_io PUBLIC cndt_octomap PRIVATE pcl_common pcl_io BZip2::BZip2)
