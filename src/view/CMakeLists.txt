# The page `cndt view` writes: the map's cells as packed typed arrays with a
# level of detail, and the browser viewer (three.js from npm plus
# viewer/src) embedded at build time. No PCL here; zlib for the cell data.
if(NOT TARGET cndt_octomap_io)
  message(STATUS "view module not built: it needs the io module (CNDT_SKIP_MODULES contains io)")
  return()
endif()
set(viewer_dir ${PROJECT_SOURCE_DIR}/viewer)
set(three_dir ${viewer_dir}/node_modules/three)
set(three_core ${three_dir}/build/three.core.min.js)
set(three_module ${three_dir}/build/three.module.min.js)
if(NOT EXISTS ${three_module} OR NOT EXISTS ${three_core})
  message(FATAL_ERROR "three.js is not installed in ${viewer_dir}/node_modules (the viewer of `cndt view` embeds it): "
                      "run scripts/install-deps.sh, or `npm ci` in viewer/; or configure with "
                      "-DCNDT_SKIP_MODULES=view to build without `cndt view`")
endif()
# The installed three.js must be the one package-lock.json pins (a stale
# node_modules after a lock update would embed another version).
file(READ ${three_dir}/package.json three_package)
string(REGEX MATCH "\"version\": *\"([^\"]+)\"" _ "${three_package}")
set(three_version "${CMAKE_MATCH_1}")
file(READ ${viewer_dir}/package-lock.json lock)
string(REGEX MATCH "\"node_modules/three\": *{[^}]*\"version\": *\"([^\"]+)\"" _ "${lock}")
if(NOT three_version STREQUAL CMAKE_MATCH_1)
  message(FATAL_ERROR "viewer/node_modules has three.js ${three_version}, viewer/package-lock.json pins "
                      "${CMAKE_MATCH_1}: run `npm ci` in viewer/ (scripts/install-deps.sh does)")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${viewer_dir}/package-lock.json ${three_dir}/package.json)

# The viewer's scripts, concatenated in this order into the page's module.
set(viewer_scripts
  ${viewer_dir}/src/loader.js
  ${viewer_dir}/src/colors.js
  ${viewer_dir}/src/orbit.js
  ${viewer_dir}/src/layers.js
  ${viewer_dir}/src/ellipsoids.js
  ${viewer_dir}/src/picking.js
  ${viewer_dir}/src/panel.js
  ${viewer_dir}/src/controls.js
  ${viewer_dir}/src/api.js
  ${viewer_dir}/src/main.js)
set(viewer_style ${viewer_dir}/src/viewer.css)
set(viewer_page ${viewer_dir}/src/page.html)
set(assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/ViewerAssets.cpp)
string(REPLACE ";" "|" viewer_scripts_arg "${viewer_scripts}")
add_custom_command(
  OUTPUT ${assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${assets_cpp} -DTHREE_CORE=${three_core} -DTHREE_MODULE=${three_module}
          -DTHREE_VERSION=${three_version} -DSCRIPTS=${viewer_scripts_arg} -DSTYLE=${viewer_style}
          -DPAGE=${viewer_page} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedViewerAssets.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/EmbedViewerAssets.cmake ${three_core} ${three_module} ${viewer_scripts}
          ${viewer_style} ${viewer_page}
  COMMENT "Embedding the viewer (three.js ${three_version}, viewer/src) into the view module"
  VERBATIM)

find_package(ZLIB REQUIRED)
cndt_add_module(view
  Base64.cpp
  CellTable.cpp
  JsonWriter.cpp
  LevelOfDetail.cpp
  MapDiff.cpp
  PackedColumns.cpp
  ViewPage.cpp
  ${assets_cpp}
)
# The assets are single string literals far beyond the 64 KiB C++ compilers
# must support (GCC and Clang take them; -Wpedantic says so).
set_source_files_properties(${assets_cpp} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
target_include_directories(cndt_octomap_view PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(cndt_octomap_view PRIVATE CNDT_VIEW_VERSION="${PROJECT_VERSION}")
# io for the colour schemes (MapColors), shared with the ColorOcTree export.
target_link_libraries(cndt_octomap_view PUBLIC cndt_octomap PRIVATE cndt_octomap_io ZLIB::ZLIB)
