#pragma once
// The browser side of the page, embedded into the library at build time
// (cmake/EmbedViewerAssets.cmake): three.js's minified modules from npm, the
// viewer's script (viewer/src/*.js, one module), its style sheet and the
// HTML skeleton with @NAME@ placeholders.

#include <string_view>

namespace cndt::view::detail {

struct ViewerAssets {
  std::string_view three_version;
  std::string_view three_core;    ///< three.core.min.js
  std::string_view three_module;  ///< three.module.min.js (imports "./three.core.min.js")
  std::string_view script;
  std::string_view style;
  std::string_view page;
};

const ViewerAssets& viewerAssets();

}  // namespace cndt::view::detail
