# Suites of the localization module (NDT-MCL and ATE), one executable per
# unit, and the end-to-end test of `cndt localize`.
cndt_add_test(test_localization_ate SOURCES test_ate.cpp LIBS cndt_octomap_localization)
cndt_add_test(test_localization_geometry SOURCES test_geometry.cpp LIBS cndt_octomap_localization)
# The filter's and the command's tests drive simulated streets.
if(NOT TARGET cndt_octomap_sim)
  return()
endif()
cndt_add_test(test_localization_ndt_mcl SOURCES test_ndt_mcl.cpp LIBS cndt_octomap_localization cndt_octomap_sim)

if(TARGET cndt AND TARGET cndt_octomap_io)
  cndt_add_test(test_localization_cli SOURCES test_localize_command.cpp
                LIBS cndt_octomap_localization cndt_octomap_sim cndt_octomap_io)
  target_include_directories(test_localization_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
  target_compile_definitions(test_localization_cli PRIVATE CNDT_EXE="$<TARGET_FILE:cndt>")
  add_dependencies(test_localization_cli cndt)
endif()
