# Suites of the evaluation module: each metric on hand-made maps with known
# answers, the runners on short simulated sequences, and `cndt eval` end to end.
if(NOT TARGET cndt_octomap_eval)
  return()
endif()

foreach(unit density accuracy lifelong variants classification radius_search scoring)
  cndt_add_test(test_eval_${unit} SOURCES test_${unit}.cpp LIBS cndt_octomap_eval)
endforeach()
cndt_add_test(test_eval_runners SOURCES test_runners.cpp LIBS cndt_octomap_eval cndt_octomap_io cndt_octomap_sim)

if(TARGET cndt)
  cndt_add_test(test_eval_cli SOURCES test_cli_eval.cpp LIBS cndt_octomap_eval cndt_octomap_sim)
  target_include_directories(test_eval_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
  target_compile_definitions(test_eval_cli PRIVATE CNDT_EXE="$<TARGET_FILE:cndt>")
  add_dependencies(test_eval_cli cndt)
endif()
