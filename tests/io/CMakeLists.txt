# One suite per reader; each runs against the real files in the shared data
# folder and against malformed files it writes into a TempDir.

cndt_add_test(test_io_kitti_format SOURCES test_kitti_format.cpp LIBS cndt_octomap_io)
cndt_add_test(test_io_kitti_sequence SOURCES test_kitti_sequence.cpp LIBS cndt_octomap_io)
cndt_add_test(test_io_pcd SOURCES test_pcd.cpp LIBS cndt_octomap_io)
cndt_add_test(test_io_scan_graph SOURCES test_scan_graph.cpp LIBS cndt_octomap_io)
cndt_add_test(test_io_log2graph SOURCES test_log2graph.cpp LIBS cndt_octomap_io)
# libbz2 here too: the suite decompresses the real scan itself, as a
# reference independent of the reader under test.
find_package(BZip2 REQUIRED)
cndt_add_test(test_io_xyz SOURCES test_xyz.cpp LIBS cndt_octomap_io BZip2::BZip2)
cndt_add_test(test_io_open_scan_source SOURCES test_open_scan_source.cpp LIBS cndt_octomap_io)
cndt_add_test(test_io_point_mask SOURCES test_point_mask.cpp LIBS cndt_octomap_io)
# The 2D occupancy grid (projection, map_server files) and a departing car.
cndt_add_test(test_io_occupancy_grid SOURCES test_occupancy_grid.cpp LIBS cndt_octomap_io)
