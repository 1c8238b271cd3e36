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
