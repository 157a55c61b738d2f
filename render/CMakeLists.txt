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
  src/video_writer.cpp
  src/sequence.cpp
  src/gltf_export.cpp
)
add_library(rubicon::render ALIAS rubicon_render)
target_include_directories(rubicon_render PUBLIC include PRIVATE src)
target_link_libraries(rubicon_render
  PUBLIC rubicon::scenes rubicon::engine
  PRIVATE PkgConfig::OSMESA PkgConfig::EGL PkgConfig::FFMPEG PkgConfig::FREETYPE fmt::fmt nlohmann_json::nlohmann_json assimp::assimp rubicon_warnings
  # Bullet only for its exact convex hull (btConvexHullComputer): the triangles of hull pieces.
  PRIVATE PkgConfig::BULLET)
