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

# pkg-config: the same consumer compiled with nothing but
# `pkg-config --cflags --libs cndt_octomap` against the installed prefix.
find_program(PKG_CONFIG_EXE NAMES pkg-config pkgconf)
if(NOT PKG_CONFIG_EXE)
  message(FATAL_ERROR "pkg-config not found (scripts/install-deps.sh installs it)")
endif()
file(GLOB_RECURSE pc_files "${WORK}/prefix/*.pc")
list(FILTER pc_files INCLUDE REGEX "/cndt_octomap\\.pc$")
if(NOT pc_files)
  message(FATAL_ERROR "cndt_octomap.pc was not installed under ${WORK}/prefix")
endif()
list(GET pc_files 0 pc_file)
get_filename_component(pc_dir "${pc_file}" DIRECTORY)
set(ENV{PKG_CONFIG_PATH} "${pc_dir}")
execute_process(COMMAND ${PKG_CONFIG_EXE} --cflags --libs cndt_octomap RESULT_VARIABLE rc
                OUTPUT_VARIABLE pc_flags ERROR_VARIABLE err OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config --cflags --libs cndt_octomap failed:\n${err}")
endif()
separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
separate_arguments(extra UNIX_COMMAND "${FLAGS}")
execute_process(COMMAND c++ ${extra} "${SOURCE}/main.cpp" -o "${WORK}/pkgconfig_consumer" ${pc_flags}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building with pkg-config's flags (${pc_flags}) failed:\n${out}${err}")
endif()
file(MAKE_DIRECTORY "${WORK}/pkgconfig")
get_filename_component(lib_dir "${pc_dir}" DIRECTORY)
set(ENV{LD_LIBRARY_PATH} "${lib_dir}")
execute_process(COMMAND "${WORK}/pkgconfig_consumer" "${WORK}/pkgconfig" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the pkg-config consumer failed (${rc}): ${out}")
endif()
message(STATUS "pkg-config consumer: ${out}")
file(REMOVE_RECURSE "${WORK}")
