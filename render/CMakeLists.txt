# rubicon_render: pictures of a replay: an offscreen GL context (OSMesa or EGL), the renderer,
# cameras and the overlay, and the encoders for MP4 video and PNG stills (docs/rendering.md).
add_library(rubicon_render
  src/gl_functions.cpp
  src/gl_context.cpp
  src/gl_context_osmesa.cpp
  src/gl_context_egl.cpp
  src/renderer.cpp
  src/scene_meshes.cpp
  src/camera.cpp
  src/text_overlay.cpp
  src/overlay_text.cpp
  src/libav.cpp
  src/video_writer.cpp
  src/sequence.cpp
  src/gltf_export.cpp
  src/glb_json.cpp
  src/viewer_run.cpp
  src/viewer_charts.cpp
  src/calendar_axis.cpp
  src/viewer_data.cpp
  src/viewer.cpp
  src/report_html.cpp
  src/report_lifts.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
)
add_library(rubicon::render ALIAS rubicon_render)
# The glTF export names rubicon and its version as the file's generator.
set_property(SOURCE src/gltf_export.cpp APPEND PROPERTY COMPILE_DEFINITIONS RUBICON_VERSION="${PROJECT_VERSION}")
target_include_directories(rubicon_render PUBLIC include PRIVATE src)
# OSMesa's and FFmpeg's headers only: the libraries are opened at run time, when the first GL
# context is made or the first video or PNG written (src/gl_context_osmesa.cpp, src/libav.hpp).
target_include_directories(rubicon_render SYSTEM PRIVATE $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:PkgConfig::FFMPEG,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(rubicon_render
  PUBLIC rubicon::runs rubicon::engine rubicon::io
  PRIVATE PkgConfig::EGL PkgConfig::FREETYPE fmt::fmt nlohmann_json::nlohmann_json assimp::assimp ${CMAKE_DL_LIBS} rubicon_warnings
  # Bullet only for its exact convex hull (btConvexHullComputer): the triangles of hull pieces.
  PRIVATE PkgConfig::BULLET)

# The viewer and the HTML report (docs/viewer.md): render/viewer/src is bundled with three.js by
# esbuild, both from the npm packages render/viewer/package-lock.json pins (installed by `npm ci`
# into a copy under the build folder, from npm's cache where it has them: cmake/npm_ci.cmake; the
# source tree is left alone), and the bundle's bytes are
# built into this library (viewer_assets.cpp), so that `rubicon view` only writes files.
find_program(RUBICON_NPM npm)
find_program(RUBICON_NODE NAMES node nodejs)
if(NOT RUBICON_NPM OR NOT RUBICON_NODE)
  message(FATAL_ERROR "rubicon's viewer needs Node.js and npm to build (three.js comes from the npm registry and is bundled "
    "with esbuild): run .ci/setup as root, which installs them (.ci/packages.txt), then configure again")
endif()
set(viewer_npm ${CMAKE_CURRENT_BINARY_DIR}/viewer-npm)
# The browser tests (tests/viewer) run with these packages too: playwright-core, gltf-validator.
set(RUBICON_VIEWER_NODE_MODULES ${viewer_npm}/node_modules CACHE INTERNAL "the viewer's npm packages")
file(MAKE_DIRECTORY ${viewer_npm})
add_custom_command(OUTPUT ${viewer_npm}/npm-ci.stamp
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/viewer/package.json ${CMAKE_CURRENT_SOURCE_DIR}/viewer/package-lock.json ${viewer_npm}
  COMMAND ${CMAKE_COMMAND} -DNPM=${RUBICON_NPM} -DBUILD_DIR=${CMAKE_BINARY_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/npm_ci.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${viewer_npm}/npm-ci.stamp
  WORKING_DIRECTORY ${viewer_npm}
  DEPENDS viewer/package.json viewer/package-lock.json
  COMMENT "npm ci: three.js, esbuild and the browser tests' packages (render/viewer/package-lock.json)"
  VERBATIM)
# Fetching them alone, to fill npm's cache for offline builds (docs/building.md).
# The library waits for it, so that the two never run the same npm ci at once.
add_custom_target(viewer_npm_packages DEPENDS ${viewer_npm}/npm-ci.stamp)
add_dependencies(rubicon_render viewer_npm_packages)
set(viewer_bundle_sources viewer/bundle.js viewer/src/main.js viewer/src/scene.js viewer/src/camera_presets.js viewer/src/measure.js viewer/src/tracks.js
  viewer/src/viewer.css)
add_custom_command(OUTPUT ${viewer_npm}/dist/viewer.js ${viewer_npm}/dist/viewer.css
  COMMAND ${RUBICON_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/bundle.js ${viewer_npm}/node_modules ${viewer_npm}/dist
  DEPENDS ${viewer_npm}/npm-ci.stamp ${viewer_bundle_sources}
  COMMENT "esbuild: the viewer and three.js into one script (render/viewer/bundle.js)"
  VERBATIM)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
          "-DNAMES=viewer.js|viewer.css|index.html|report.css"
          "-DFILES=${viewer_npm}/dist/viewer.js|${viewer_npm}/dist/viewer.css|${CMAKE_CURRENT_SOURCE_DIR}/viewer/src/index.html|${CMAKE_CURRENT_SOURCE_DIR}/viewer/src/report.css"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed.cmake
  DEPENDS ${viewer_npm}/dist/viewer.js ${viewer_npm}/dist/viewer.css viewer/src/index.html viewer/src/report.css viewer/embed.cmake
  COMMENT "Building the viewer's files into rubicon (viewer_assets.cpp)"
  VERBATIM)
