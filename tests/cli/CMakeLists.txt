# End-to-end tests of the `cndt` command: GoogleTest executables that run the
# built binary on the real data in ../shared/data and on malformed files they
# write into a TempDir, and check the outputs with plain OctoMap, the
# library's own readers and Debian's octomap-tools.
if(NOT TARGET cndt)
  return()
endif()

# octomap-tools (scripts/install-deps.sh); the tests that need them skip
# when they are missing.
find_program(CNDT_CONVERT_OCTREE convert_octree)
find_program(CNDT_COMPARE_OCTREES compare_octrees)
find_program(CNDT_GRAPH2TREE graph2tree)

foreach(suite basics map update export info bad_input progress crash_safety clean dynamicmap inputs exit_codes interrupt)
  cndt_add_test(test_cli_${suite} SOURCES test_${suite}.cpp LIBS cndt_octomap_io)
  target_compile_definitions(test_cli_${suite} PRIVATE
    CNDT_EXE="$<TARGET_FILE:cndt>"
    CNDT_PROJECT_VERSION="${PROJECT_VERSION}"
    CNDT_CONVERT_OCTREE="$<$<BOOL:${CNDT_CONVERT_OCTREE}>:${CNDT_CONVERT_OCTREE}>"
    CNDT_COMPARE_OCTREES="$<$<BOOL:${CNDT_COMPARE_OCTREES}>:${CNDT_COMPARE_OCTREES}>"
    CNDT_GRAPH2TREE="$<$<BOOL:${CNDT_GRAPH2TREE}>:${CNDT_GRAPH2TREE}>")
  add_dependencies(test_cli_${suite} cndt)
endforeach()

# `cndt view`, built with the view module.
if(TARGET cndt_octomap_view)
  cndt_add_test(test_cli_view SOURCES test_view.cpp LIBS cndt_octomap_io cndt_octomap_view)
  target_compile_definitions(test_cli_view PRIVATE CNDT_EXE="$<TARGET_FILE:cndt>")
  add_dependencies(test_cli_view cndt)
endif()

# octovis-config/view.sh: which octovis it runs and the camera it gives it.
add_test(NAME OctovisConfig.ViewShUsesTheOctovisThatDrawsAndTheSavedCamera
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view_sh_test.sh $<TARGET_FILE:cndt> ${PROJECT_SOURCE_DIR}
    ${CNDT_DATA_DIR}/semantickitti-tiny/sequences/00)

# The examples marked in the docs (<!-- example: ... -->) run, and print the
# figures the docs quote.
find_program(CNDT_PYTHON3 python3)
if(CNDT_PYTHON3)
  add_test(NAME Docs.MarkedExamplesPrintWhatTheDocsQuote
    COMMAND ${CNDT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_examples.py --cndt $<TARGET_FILE:cndt>
      --data ${CNDT_DATA_DIR} ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/cli.md)
  # The README's copy of the demo's output against a run of the demo (about a
  # minute on 2 cores). Not in a sanitizer build: the demo maps 240 scans
  # three times, and the figures it prints do not depend on the build.
  if(NOT CNDT_SANITIZERS)
    add_test(NAME Docs.ReadmeQuotesWhatTheDemoPrints
      COMMAND ${CNDT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_demo.py --cndt $<TARGET_FILE:cndt>
        --demo ${PROJECT_SOURCE_DIR}/scripts/demo.sh ${PROJECT_SOURCE_DIR}/README.md)
    set_tests_properties(Docs.ReadmeQuotesWhatTheDemoPrints PROPERTIES TIMEOUT 900)
  endif()
endif()
