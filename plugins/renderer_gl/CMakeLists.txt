# The OpenGL renderer (README.md). Three plain libraries that tests, benchmarks and the command line
# link directly, and the Renderer plugin around them:
#   signwright_render_core   camera presets, CPU skinning (PosedBody) and the outline's contours; no GL
#   signwright_gl_headless   an EGL surfaceless OpenGL 3.3 context (command line, tests)
#   signwright_renderer_gl   the renderer (libepoxy)
#   sw_renderer_gl           the plugin
include(${PROJECT_SOURCE_DIR}/cmake/SignwrightEmbedFile.cmake)
find_package(PkgConfig REQUIRED)
pkg_check_modules(epoxy REQUIRED IMPORTED_TARGET epoxy)

add_library(signwright_render_core STATIC src/camera_presets.cpp src/contours.cpp src/posed_body.cpp)
target_include_directories(signwright_render_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(signwright_render_core PUBLIC Signwright::kernel)
signwright_warnings(signwright_render_core)

add_library(signwright_gl_headless STATIC src/headless_context.cpp)
target_include_directories(signwright_gl_headless PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Public: whoever makes a context calls GL in it (through epoxy, as the renderer does).
target_link_libraries(signwright_gl_headless PUBLIC Signwright::kernel PkgConfig::epoxy)
signwright_warnings(signwright_gl_headless)

add_library(signwright_renderer_gl STATIC src/gl_renderer.cpp src/gl_objects.cpp
  src/lifelike_pass.cpp src/outline_pass.cpp src/wireframe_pass.cpp)
foreach(shader surface.vert:surfaceVertex lifelike.frag:lifelikeFragment
               outline_fill.vert:outlineFillVertex outline_fill.frag:outlineFillFragment
               fullscreen.vert:fullscreenVertex
               outline_lines.vert:outlineLinesVertex outline_lines.frag:outlineLinesFragment
               outline_resolve.frag:outlineResolveFragment wireframe.frag:wireframeFragment)
  string(REPLACE ":" ";" parts ${shader})
  list(GET parts 0 file)
  list(GET parts 1 function)
  signwright_embed_file(signwright_renderer_gl ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${file}
    signwright::render::shaders ${function})
endforeach()
target_include_directories(signwright_renderer_gl
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(signwright_renderer_gl PUBLIC signwright_render_core
  PRIVATE PkgConfig::epoxy ${CMAKE_DL_LIBS})
signwright_warnings(signwright_renderer_gl)

if(COMMAND signwright_add_plugin)
  signwright_add_plugin(sw_renderer_gl
    SOURCES src/plugin_export.cpp
    METADATA ${CMAKE_CURRENT_SOURCE_DIR}/sw_renderer_gl.json
    LIBS signwright_renderer_gl)
endif()
