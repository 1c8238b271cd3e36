# Run as a script (cmake -P) at build time: writes OUTPUT, a C++ source that
# holds the browser side of `cndt view` as string constants, so that the page
# needs no file beside the cndt binary:
#   THREE_CORE, THREE_MODULE  three.js's minified modules (npm, viewer/node_modules)
#   THREE_VERSION             their version, shown in the page
#   SCRIPTS                   ("|"-separated) the viewer's scripts, concatenated in this order into one module
#   STYLE, PAGE               its style sheet and the HTML skeleton
# Every text goes inside a <script> or <style> element of the page, so none
# may contain "</script", "</style" or "<!--" (the HTML parser would end or
# re-enter the element there); three.module.min.js must import its core as
# "./three.core.min.js", which the page rewrites to the core's blob URL.
cmake_minimum_required(VERSION 3.16)

set(delimiter "cndt_asset")

function(read_checked path out_var)
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "viewer asset ${path} does not exist")
  endif()
  file(READ "${path}" text)
  string(TOLOWER "${text}" lower)
  foreach(forbidden "</script" "</style" "<!--" ")${delimiter}\"")
    string(FIND "${lower}" "${forbidden}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${path} contains \"${forbidden}\" at byte ${at}: it cannot be inlined into the page")
    endif()
  endforeach()
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()

read_checked("${THREE_CORE}" three_core)
read_checked("${THREE_MODULE}" three_module)
string(FIND "${three_module}" "\"./three.core.min.js\"" core_import)
if(core_import EQUAL -1)
  message(FATAL_ERROR "${THREE_MODULE} does not import \"./three.core.min.js\": this three.js is laid out "
                      "differently from the one the viewer was written for (see viewer/package.json)")
endif()
set(script "")
string(REPLACE "|" ";" SCRIPTS "${SCRIPTS}")  # "|"-separated: a ";" would split the command line
foreach(file IN LISTS SCRIPTS)
  read_checked("${file}" text)
  get_filename_component(name "${file}" NAME)
  string(APPEND script "// ---- ${name}\n${text}\n")
endforeach()
read_checked("${STYLE}" style)
# The skeleton is HTML itself: only the raw-string delimiter matters there.
file(READ "${PAGE}" page)

set(body "")
foreach(pair "three_core:three_core" "three_module:three_module" "script:script" "style:style" "page:page")
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 field)
  list(GET pair 1 var)
  string(APPEND body "  a.${field} = std::string_view(R\"${delimiter}(${${var}})${delimiter}\");\n")
endforeach()

file(WRITE "${OUTPUT}.tmp" "// Generated at build time by cmake/EmbedViewerAssets.cmake; do not edit.
#include \"ViewerAssets.h\"

namespace cndt::view::detail {

const ViewerAssets& viewerAssets() {
  static const ViewerAssets assets = [] {
    ViewerAssets a;
    a.three_version = \"${THREE_VERSION}\";
${body}    return a;
  }();
  return assets;
}

}  // namespace cndt::view::detail
")
# Only a changed source is recompiled.
execute_process(COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${OUTPUT}.tmp" "${OUTPUT}")
file(REMOVE "${OUTPUT}.tmp")
