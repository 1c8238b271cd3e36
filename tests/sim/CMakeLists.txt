# Suites of the scene simulator, one executable per unit.
# cndt_add_test adds the calling folder's support/ to the include path, which
# here is tests/sim/support; TempDir.h lives in tests/support.
foreach(unit geometry trajectory lidar scenario ground_truth writer pose_error)
  cndt_add_test(test_sim_${unit} SOURCES test_${unit}.cpp LIBS cndt_octomap_sim cndt_octomap_io)
  target_include_directories(test_sim_${unit} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
endforeach()
