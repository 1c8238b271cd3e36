find_package(GTest REQUIRED)
include(GoogleTest)

# cndt_add_test(NAME SOURCES... LIBS lib...): one GoogleTest executable per
# unit; the data folder and a temp-dir helper come with it.
function(cndt_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE CNDT_DATA_DIR="${CNDT_DATA_DIR}"
                             CNDT_BINARY_DIR="${PROJECT_BINARY_DIR}"
                             CNDT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  cndt_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120)
endfunction()

cndt_add_test(test_atomic_file SOURCES test_atomic_file.cpp LIBS cndt_octomap)
cndt_add_test(test_semantic_kitti_labels SOURCES test_semantic_kitti_labels.cpp LIBS cndt_octomap)
cndt_add_test(test_ndt_model SOURCES test_ndt_model.cpp LIBS cndt_octomap cndt_octomap_io)

# Modules add their suites here.
foreach(module io sim eval localization cli)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()
