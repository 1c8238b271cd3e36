# The Python module's tests: one ctest per pytest file, each importing the
# module from the build tree (build/python). Skipped, with a message, when
# the interpreter has no pytest.
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import pytest"
                RESULT_VARIABLE pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(pytest_missing)
  message(STATUS "Python tests: skipped, ${Python3_EXECUTABLE} cannot import pytest (Debian: python3-pytest)")
  return()
endif()

set(cndt_cli "")
if(TARGET cndt)
  set(cndt_cli "$<TARGET_FILE:cndt>")
endif()
foreach(suite test_tree test_errors test_kitti test_simulator test_example test_stubs test_occupancy_grid)
  add_test(NAME Python.${suite}
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/${suite}.py")
  set_tests_properties(Python.${suite} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;CNDT_DATA_DIR=${CNDT_DATA_DIR};CNDT_CLI=${cndt_cli};CNDT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    TIMEOUT 300)
endforeach()

add_test(NAME Python.InstalledPackageImports
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/installed-work
    "-DPYTHON=${Python3_EXECUTABLE}" "-DPACKAGE_DIR=${CNDT_PYTHON_INSTALL_DIR}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/installed.cmake)
