# Installs the build tree into a temporary prefix, then configures, builds
# and runs tests/consumer against it with find_package(cndt_octomap).
#   cmake -DBUILD_DIR=... -DSOURCE=... -DWORK=... -P run.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE}" -B "${WORK}/build"
                        "-DCMAKE_PREFIX_PATH=${WORK}/prefix" -DCMAKE_BUILD_TYPE=Release
                        "-DCMAKE_CXX_FLAGS=${FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed:\n${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK}/build" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed:\n${out}${err}")
endif()
execute_process(COMMAND "${WORK}/build/consumer" "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer failed: ${out}")
endif()
# The OcTree program: the same output on octomap::OcTree and on the swapped type.
foreach(kind octree swapped)
  file(MAKE_DIRECTORY "${WORK}/${kind}")
  execute_process(COMMAND "${WORK}/build/octree_program_${kind}" "${WORK}/${kind}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out_${kind} ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "octree_program_${kind} failed (${rc}):\n${out_${kind}}${err}")
  endif()
endforeach()
message(STATUS "octree_program on octomap::OcTree:\n${out_octree}")
if(NOT out_octree STREQUAL out_swapped)
  message(FATAL_ERROR "octree_program differs on ClusteredNdtOcTree:\n${out_swapped}")
endif()
file(REMOVE_RECURSE "${WORK}")
