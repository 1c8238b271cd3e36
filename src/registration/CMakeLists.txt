# Registration of scans against the map being built (P2D-NDT on the map's
# Gaussians) and pose refinement while mapping. Reads the tree by const
# reference; TBB (for the sums) stays private.
cndt_add_module(registration
  PoseRefiner.cpp
  ScanMatcher.cpp
)
target_link_libraries(cndt_octomap_registration PUBLIC cndt_octomap PRIVATE TBB::tbb)
