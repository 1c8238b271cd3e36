# Suites of the registration module: the scan matcher on real KITTI frames
# with known offsets, and pose refinement on the real drive.
if(NOT TARGET cndt_octomap_registration OR NOT TARGET cndt_octomap_io)
  return()
endif()
cndt_add_test(test_scan_matcher SOURCES test_scan_matcher.cpp LIBS cndt_octomap_registration cndt_octomap_io)
cndt_add_test(test_pose_refiner SOURCES test_pose_refiner.cpp LIBS cndt_octomap_registration cndt_octomap_io)
