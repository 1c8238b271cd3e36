# The view module: its tables and page (GoogleTest), and the page in a real
# browser: headless Chromium from Debian (scripts/install-deps.sh) loads the
# pages of small simulated maps and the checks read what it renders
# (test_viewer.py; skipped when there is no Chromium).
if(NOT TARGET cndt_octomap_view)  # not built (it needs io)
  return()
endif()
find_package(ZLIB REQUIRED)
cndt_add_test(test_view_cell_table SOURCES test_cell_table.cpp LIBS cndt_octomap_view)
cndt_add_test(test_view_page SOURCES test_view_page.cpp LIBS cndt_octomap_view ZLIB::ZLIB)

if(NOT TARGET cndt OR NOT TARGET cndt_octomap_sim)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "viewer browser tests not registered: no python3")
  return()
endif()
set(viewer_work ${CMAKE_CURRENT_BINARY_DIR}/viewer-work)
set(viewer_test ${CMAKE_CURRENT_SOURCE_DIR}/test_viewer.py)
add_test(NAME Viewer.MakeMaps
  COMMAND Python3::Interpreter ${viewer_test} make-maps --cndt $<TARGET_FILE:cndt> --work ${viewer_work})
set_tests_properties(Viewer.MakeMaps PROPERTIES FIXTURES_SETUP viewer_maps TIMEOUT 600)
# Both pages in one browser: starting Chromium is most of the time.
add_test(NAME Viewer.PagesInChromium COMMAND Python3::Interpreter ${viewer_test} pages --work ${viewer_work})
set_tests_properties(Viewer.PagesInChromium PROPERTIES FIXTURES_REQUIRED viewer_maps SKIP_RETURN_CODE 77 TIMEOUT 600)
