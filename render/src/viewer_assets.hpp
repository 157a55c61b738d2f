#pragma once
// The viewer's files, built into rubicon: render/CMakeLists.txt bundles render/viewer/src with
// three.js (esbuild) and generates viewer_assets.cpp, which holds their bytes.

#include <string_view>

namespace rubicon::render::viewer {

// "viewer.js" (three.js and the viewer, minified), "viewer.css", "index.html" (the page's
// template), "report.css". Throws std::logic_error for any other name.
std::string_view asset(std::string_view name);

}  // namespace rubicon::render::viewer
