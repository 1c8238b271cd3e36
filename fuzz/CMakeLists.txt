# libFuzzer targets for every reader of outside data (built with
# -DCNDT_BUILD_FUZZERS=ON and clang; scripts/fuzz.sh builds and runs them).
# Seed corpora come from the real files in ../shared/data, generated at
# build time (make_corpus.sh), plus the regression inputs in tests/corpus/.
set(CNDT_FUZZ_TARGETS fuzz_ot fuzz_kitti fuzz_pcd fuzz_scan_graph fuzz_log2graph fuzz_xyz)
foreach(target ${CNDT_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE cndt_octomap cndt_octomap_io)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_corpus
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.sh ${CNDT_DATA_DIR} ${PROJECT_SOURCE_DIR}/tests/corpus
          ${CMAKE_CURRENT_BINARY_DIR}/corpus $<TARGET_FILE:cndt>
  COMMENT "Seed corpora from ../shared/data")
add_dependencies(fuzz_corpus cndt)
