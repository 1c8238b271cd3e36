find_package(benchmark REQUIRED)

# Per-scan update time and map memory of every mode against octomap::OcTree
# on the real KITTI scans, in one executable, with a ratio table at the end.
add_executable(bench_update bench_update.cpp BenchData.cpp)
target_link_libraries(bench_update PRIVATE cndt_octomap cndt_octomap_io benchmark::benchmark)
target_compile_definitions(bench_update PRIVATE CNDT_DATA_DIR="${CNDT_DATA_DIR}")
cndt_set_warnings(bench_update)

# The same scans, split by pipeline step: which steps scale with threads.
add_executable(bench_stages bench_stages.cpp BenchData.cpp)
target_link_libraries(bench_stages PRIVATE cndt_octomap cndt_octomap_io)
target_compile_definitions(bench_stages PRIVATE CNDT_DATA_DIR="${CNDT_DATA_DIR}")
cndt_set_warnings(bench_stages)

# Long simulated runs: per-scan time as the map grows, memory over 5000 scans.
if(TARGET cndt_octomap_sim)
  add_executable(bench_soak bench_soak.cpp BenchData.cpp)
  target_link_libraries(bench_soak PRIVATE cndt_octomap cndt_octomap_io cndt_octomap_sim)
  target_compile_definitions(bench_soak PRIVATE CNDT_DATA_DIR="${CNDT_DATA_DIR}")
  cndt_set_warnings(bench_soak)
  # The free-side clamp's default, chosen by measurement on simulated traffic.
  add_executable(bench_free_clamp bench_free_clamp.cpp)
  target_link_libraries(bench_free_clamp PRIVATE cndt_octomap cndt_octomap_sim)
  cndt_set_warnings(bench_free_clamp)
endif()

# Size and write time of `cndt view`'s page for millions of cells (a
# synthetic street); bench/viewer_frames.py measures it in a browser.
if(TARGET cndt_octomap_view)
  add_executable(bench_view_page bench_view_page.cpp)
  target_link_libraries(bench_view_page PRIVATE cndt_octomap cndt_octomap_view)
  cndt_set_warnings(bench_view_page)
endif()

# Per-scan CPU/wall time and peak RSS against octomap::OcTree and, with
# CNDT_BENCH_PEERS=ON, against DUFOMap and Bonxai built from their own
# sources (scripts/bench-peers.sh). The peers are compiled into this
# executable only, each adapter at the standard its peer needs.
option(CNDT_BENCH_PEERS "Build DUFOMap and Bonxai into bench_peers (from CNDT_PEERS_DIR)" OFF)
set(CNDT_PEERS_DIR "${CMAKE_SOURCE_DIR}/../shared/peers" CACHE PATH
    "Folder holding the peers' sources (dufomap/, bonxai/) for CNDT_BENCH_PEERS")
add_executable(bench_peers bench_peers.cpp BenchData.cpp peers/NoPeers.cpp)
target_link_libraries(bench_peers PRIVATE cndt_octomap cndt_octomap_io TBB::tbb)
target_compile_definitions(bench_peers PRIVATE CNDT_DATA_DIR="${CNDT_DATA_DIR}")
cndt_set_warnings(bench_peers)

if(CNDT_BENCH_PEERS)
  set(_dufomap "${CNDT_PEERS_DIR}/dufomap")
  find_package(PkgConfig QUIET)
  find_package(OpenMP QUIET)
  find_path(CNDT_LZF_INCLUDE liblzf/lzf.h)
  find_library(CNDT_LZF_LIBRARY lzf)
  find_library(CNDT_LZ4_LIBRARY lz4)
  if(NOT EXISTS "${_dufomap}/include/ufo/map/ufomap.hpp")
    message(STATUS "bench_peers: DUFOMap skipped, no sources at ${_dufomap}")
  elseif(NOT OpenMP_CXX_FOUND OR NOT CNDT_LZF_INCLUDE OR NOT CNDT_LZF_LIBRARY OR NOT CNDT_LZ4_LIBRARY)
    message(STATUS "bench_peers: DUFOMap skipped, it needs OpenMP, liblzf-dev and liblz4-dev")
  else()
    message(STATUS "bench_peers: DUFOMap from ${_dufomap}")
    # UFOMap is C++20 and header-only for what the benchmark calls.
    add_library(bench_peer_dufomap STATIC peers/DufomapPeer.cpp)
    set_target_properties(bench_peer_dufomap PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON
                                                        CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
    target_include_directories(bench_peer_dufomap SYSTEM PRIVATE "${_dufomap}/include" "${CNDT_LZF_INCLUDE}")
    target_compile_definitions(bench_peer_dufomap PRIVATE UFO_PARALLEL=1)
    target_link_libraries(bench_peer_dufomap PRIVATE OpenMP::OpenMP_CXX TBB::tbb ${CNDT_LZF_LIBRARY}
                                                     ${CNDT_LZ4_LIBRARY})
    target_link_libraries(bench_peers PRIVATE bench_peer_dufomap)
    target_compile_definitions(bench_peers PRIVATE CNDT_HAVE_DUFOMAP)
  endif()

  set(_bonxai "${CNDT_PEERS_DIR}/bonxai")
  if(NOT EXISTS "${_bonxai}/bonxai_map/src/probabilistic_map.cpp")
    message(STATUS "bench_peers: Bonxai skipped, no sources at ${_bonxai}")
  else()
    message(STATUS "bench_peers: Bonxai from ${_bonxai}")
    # Bonxai's map is one source file over its header-only core, built here
    # from its folder as it is (C++17, Eigen).
    add_library(bench_peer_bonxai STATIC peers/BonxaiPeer.cpp "${_bonxai}/bonxai_map/src/probabilistic_map.cpp")
    set_target_properties(bench_peer_bonxai PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_include_directories(bench_peer_bonxai SYSTEM PRIVATE "${_bonxai}/bonxai_core/include"
                                                                "${_bonxai}/bonxai_map/include")
    target_link_libraries(bench_peer_bonxai PRIVATE Eigen3::Eigen)
    target_link_libraries(bench_peers PRIVATE bench_peer_bonxai)
    target_compile_definitions(bench_peers PRIVATE CNDT_HAVE_BONXAI)
  endif()
else()
  message(STATUS "bench_peers: DUFOMap and Bonxai off (CNDT_BENCH_PEERS=OFF)")
endif()

# A smoke run on two scans: the benchmark still starts, builds the baseline
# and both NDT modes in child processes and prints its table; any child that
# fails fails the run (the slower structures are left out: the suite also
# runs under ASan).
if(CNDT_BUILD_TESTS)
  add_test(NAME bench_peers_smoke
           COMMAND bench_peers --quick --scans 2 --structures OcTree-discretize,ndt-om,c-ndt-om)
endif()
