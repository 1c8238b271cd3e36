cmake_minimum_required(VERSION 3.16)
project(cndt_octomap VERSION 0.1.0 LANGUAGES CXX)

# Default the build type only when the user did not choose one, so that
# -DCMAKE_BUILD_TYPE=Debug keeps working.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build the libraries as shared objects" ON)
option(CNDT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CNDT_BUILD_BENCHMARKS "Build the benchmarks in bench/ (Google Benchmark)" ON)
option(CNDT_BUILD_TOOLS "Build the cndt command" ON)
option(CNDT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(CNDT_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang; see scripts/fuzz.sh)" OFF)
set(CNDT_BUILD_PYTHON "AUTO" CACHE STRING
    "Build the cndt_octomap Python module: AUTO (when Python 3, numpy and pybind11 are found), ON, OFF")
set_property(CACHE CNDT_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(CNDT_SKIP_MODULES "" CACHE STRING "Modules (io, sim, eval, localization) not to build, for partial builds")
set(CNDT_SANITIZERS "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(CndtTargetOptions)
include(GNUInstallDirs)

if(CNDT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CNDT_BUILD_FUZZERS needs clang (CXX=clang++)")
  endif()
  # Coverage for the fuzzer and AddressSanitizer everywhere, the fuzzer's
  # main only in the targets.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CNDT_SANITIZERS)
  add_compile_options(-fsanitize=${CNDT_SANITIZERS} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${CNDT_SANITIZERS})
endif()

find_package(octomap REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)

# Where tests, benchmarks and the demo find the shared real data.
set(CNDT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder with the real LiDAR scans and maps (../shared/data)")

add_subdirectory(src)

if(CNDT_BUILD_TOOLS)
  add_subdirectory(tools)
endif()

# The Python module needs the io, sim, eval and registration modules.
set(CNDT_PYTHON_ENABLED FALSE)
if(NOT CNDT_BUILD_PYTHON STREQUAL "OFF")
  include(CndtPython)
  if(CNDT_SANITIZERS AND CNDT_BUILD_PYTHON STREQUAL "AUTO")
    # An extension built with -fsanitize needs the sanitizer runtime
    # preloaded into python; the sanitizer pass tests the C++ alone.
    set(CNDT_PYTHON_FOUND FALSE)
    set(CNDT_PYTHON_SKIPPED "not with CNDT_SANITIZERS (python would need the sanitizer runtime preloaded)")
  endif()
  set(cndt_python_needs io sim eval registration)
  set(cndt_python_skipped_needs "")
  foreach(module ${cndt_python_needs})
    if(module IN_LIST CNDT_SKIP_MODULES)
      list(APPEND cndt_python_skipped_needs ${module})
    endif()
  endforeach()
  if(CNDT_PYTHON_FOUND AND NOT cndt_python_skipped_needs)
    set(CNDT_PYTHON_ENABLED TRUE)
    add_subdirectory(python)
    message(STATUS "cndt_octomap Python module: on (${Python3_EXECUTABLE}, pybind11 ${pybind11_VERSION})")
  else()
    if(cndt_python_skipped_needs)
      set(CNDT_PYTHON_SKIPPED "CNDT_SKIP_MODULES leaves out ${cndt_python_skipped_needs}, which it binds")
    endif()
    if(CNDT_BUILD_PYTHON STREQUAL "ON")
      message(FATAL_ERROR "CNDT_BUILD_PYTHON=ON, but ${CNDT_PYTHON_SKIPPED}")
    endif()
    message(STATUS "cndt_octomap Python module: skipped, ${CNDT_PYTHON_SKIPPED} (-DCNDT_BUILD_PYTHON=OFF silences this)")
  endif()
else()
  message(STATUS "cndt_octomap Python module: off (CNDT_BUILD_PYTHON=OFF)")
endif()

if(CNDT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(CNDT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(CNDT_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# ---- install and package export ---------------------------------------------
include(CMakePackageConfigHelpers)
install(DIRECTORY include/cndt_octomap DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT cndt_octomapTargets
        NAMESPACE cndt_octomap::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cndt_octomap)
configure_package_config_file(cmake/cndt_octomapConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/cndt_octomapConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cndt_octomap)
write_basic_package_version_file(
  "${CMAKE_CURRENT_BINARY_DIR}/cndt_octomapConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/cndt_octomapConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/cndt_octomapConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cndt_octomap)
# For pkg-config users (`pkg-config --cflags --libs cndt_octomap`): the core
# library. The file names its paths relative to itself, so an installed tree
# can be moved (or installed with --prefix) and still be found.
file(RELATIVE_PATH CNDT_PC_RELATIVE_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" CNDT_PC_RELATIVE_PREFIX "${CNDT_PC_RELATIVE_PREFIX}")
configure_file(cmake/cndt_octomap.pc.in "${CMAKE_CURRENT_BINARY_DIR}/cndt_octomap.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/cndt_octomap.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
