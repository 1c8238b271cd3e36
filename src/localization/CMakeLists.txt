# NDT-MCL localization on the maps and its score, the absolute
# trajectory error. Reads a ClusteredNdtOcTree by const reference and never
# writes to it; TBB (for the per-particle work) stays private.
cndt_add_module(localization
  Ate.cpp
  MapGaussianGrid.cpp
  NdtMcl.cpp
  Odometry.cpp
  Pose2.cpp
  ScanCells.cpp
  TumTrajectory.cpp
)
target_link_libraries(cndt_octomap_localization PUBLIC cndt_octomap PRIVATE TBB::tbb)
