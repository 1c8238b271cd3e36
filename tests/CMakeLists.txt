find_package(GTest REQUIRED)
include(GoogleTest)

# cndt_add_test(NAME SOURCES... LIBS lib...): one GoogleTest executable per
# unit; the data folder and a temp-dir helper come with it.
set(CNDT_TEST_SUPPORT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/support)
function(cndt_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CNDT_TEST_SUPPORT_DIR})
  target_compile_definitions(${name} PRIVATE CNDT_DATA_DIR="${CNDT_DATA_DIR}"
                             CNDT_BINARY_DIR="${PROJECT_BINARY_DIR}"
                             CNDT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  cndt_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120)
endfunction()

cndt_add_test(test_atomic_file SOURCES test_atomic_file.cpp LIBS cndt_octomap)
cndt_add_test(test_semantic_kitti_labels SOURCES test_semantic_kitti_labels.cpp LIBS cndt_octomap)
cndt_add_test(test_ndt_model SOURCES test_ndt_model.cpp LIBS cndt_octomap cndt_octomap_io)
cndt_add_test(test_octomap_mode SOURCES test_octomap_mode.cpp LIBS cndt_octomap cndt_octomap_io)
cndt_add_test(test_tree_io SOURCES test_tree_io.cpp LIBS cndt_octomap cndt_octomap_io)
cndt_add_test(test_octomap_files SOURCES test_octomap_files.cpp LIBS cndt_octomap)
cndt_add_test(test_octree_node_api SOURCES test_octree_node_api.cpp LIBS cndt_octomap)
cndt_add_test(test_range_limits SOURCES test_range_limits.cpp LIBS cndt_octomap)
cndt_add_test(test_tree_copy SOURCES test_tree_copy.cpp LIBS cndt_octomap)
cndt_add_test(test_thread_count SOURCES test_thread_count.cpp LIBS cndt_octomap)
cndt_add_test(test_clustered_update SOURCES test_clustered_update.cpp LIBS cndt_octomap)
cndt_add_test(test_cluster_index SOURCES test_cluster_index.cpp LIBS cndt_octomap)
cndt_add_test(test_membership SOURCES test_membership.cpp LIBS cndt_octomap)
cndt_add_test(test_determinism SOURCES test_determinism.cpp LIBS cndt_octomap cndt_octomap_io)
cndt_add_test(test_crash_safety SOURCES test_crash_safety.cpp LIBS cndt_octomap)
cndt_add_test(test_fuzz_regressions SOURCES test_fuzz_regressions.cpp LIBS cndt_octomap)
# The update's internal building blocks (header-only, in src/core).
cndt_add_test(test_update_internals SOURCES test_update_internals.cpp LIBS cndt_octomap)
target_include_directories(test_update_internals PRIVATE ${PROJECT_SOURCE_DIR}/src/core)

# ---- registration with OctoMap's factory, however the library is linked -------
# read_map names no cndt symbol; the tree type must still be known.
add_executable(linking_write_map linking/write_map.cpp)
target_link_libraries(linking_write_map PRIVATE cndt_octomap)
# Shared library under --as-needed, registration hook from the target.
add_executable(linking_read_shared_as_needed linking/read_map.cpp)
target_link_libraries(linking_read_shared_as_needed PRIVATE cndt_octomap)
target_link_options(linking_read_shared_as_needed PRIVATE -Wl,--as-needed)
# A static archive of the same objects: with the hook it registers...
add_library(cndt_octomap_static_for_tests STATIC $<TARGET_OBJECTS:cndt_octomap_objects>)
target_link_libraries(cndt_octomap_static_for_tests PUBLIC octomap octomath TBB::tbb)
add_executable(linking_read_static linking/read_map.cpp ${PROJECT_SOURCE_DIR}/cmake/cndt_octomap_register.cpp)
target_include_directories(linking_read_static PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(linking_read_static PRIVATE cndt_octomap_static_for_tests)
# ...and without it the linker drops the tree (the pitfall the hook exists for).
add_executable(linking_read_static_without_hook linking/read_map.cpp)
target_link_libraries(linking_read_static_without_hook PRIVATE cndt_octomap_static_for_tests)
add_test(NAME TreeTypeRegistration.AnyLinkage
  COMMAND ${CMAKE_COMMAND} -DWRITER=$<TARGET_FILE:linking_write_map>
    "-DREADERS=$<TARGET_FILE:linking_read_shared_as_needed>=0;$<TARGET_FILE:linking_read_static>=0;$<TARGET_FILE:linking_read_static_without_hook>=1"
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/linking-work -P ${CMAKE_CURRENT_SOURCE_DIR}/linking/run.cmake)

# ---- the installed package works from another project ------------------------------
set(CNDT_CONSUMER_FLAGS "")
if(CNDT_SANITIZERS)
  set(CNDT_CONSUMER_FLAGS "-fsanitize=${CNDT_SANITIZERS}")  # a sanitized library needs a sanitized program
endif()
add_test(NAME Package.ConsumerProjectBuildsAgainstInstall
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    "-DFLAGS=${CNDT_CONSUMER_FLAGS}"
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-work -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(Package.ConsumerProjectBuildsAgainstInstall PROPERTIES TIMEOUT 600)

# The Python module's pytest suites (when the module is built).
if(CNDT_PYTHON_ENABLED)
  add_subdirectory(python)
endif()

# Modules add their suites here.
foreach(module io sim registration eval localization view cli)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt" AND NOT module IN_LIST CNDT_SKIP_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()
