# The installed package imports from its install folder, its extension
# finding the libraries installed beside it (the rpath), not the build tree's.
#   -DBUILD_DIR= -DWORK= -DPYTHON= -DPACKAGE_DIR=(relative to the prefix)
file(REMOVE_RECURSE "${WORK}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK}"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
foreach(f __init__.py __init__.pyi py.typed)
  if(NOT EXISTS "${WORK}/${PACKAGE_DIR}/cndt_octomap/${f}")
    message(FATAL_ERROR "not installed: ${PACKAGE_DIR}/cndt_octomap/${f}")
  endif()
endforeach()
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env "PYTHONPATH=${WORK}/${PACKAGE_DIR}" PYTHONDONTWRITEBYTECODE=1
          "${PYTHON}" -c "import cndt_octomap, os; t = cndt_octomap.ClusteredNdtOcTree(0.5); t.insert_point_cloud([[1.0, 2.0, 0.5]], (0, 0, 0)); assert t.scan_count == 1; print(os.path.dirname(cndt_octomap.__file__))"
  WORKING_DIRECTORY "${WORK}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE where ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed package does not import: ${err}")
endif()
string(STRIP "${where}" where)
if(NOT where STREQUAL "${WORK}/${PACKAGE_DIR}/cndt_octomap")
  message(FATAL_ERROR "imported ${where}, not the installed package")
endif()
