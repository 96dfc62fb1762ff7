# The generated avatar (plugins/avatar_generated), the OpenGL renderer (plugins/renderer_gl) and
# `signwright render`. Render tests draw on headless Mesa: EGL surfaceless with llvmpipe.
find_package(PkgConfig REQUIRED)
pkg_check_modules(render_test_epoxy REQUIRED IMPORTED_TARGET epoxy)
find_package(PNG REQUIRED)

signwright_add_test(avatar_generated_tests
  SOURCES generated_avatar_test.cpp camera_presets_test.cpp contours_test.cpp avatar_test_support.cpp
  LIBS signwright_avatar_generated signwright_render_core LABELS unit)

signwright_add_test(renderer_gl_tests
  SOURCES renderer_test.cpp avatar_test_support.cpp
  LIBS signwright_renderer_gl signwright_gl_headless signwright_avatar_generated
       PkgConfig::render_test_epoxy
  LABELS render)

# `signwright render` as a process, with the plugins built into bin/plugins.
if(EXISTS ${PROJECT_SOURCE_DIR}/ui/cli/command_render.cpp)
  signwright_add_test(render_command_tests
    SOURCES render_command_test.cpp ${PROJECT_SOURCE_DIR}/tests/cli/run_command.cpp
    LIBS Signwright::kernel PNG::PNG LABELS render)
  target_include_directories(render_command_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
  add_dependencies(render_command_tests signwright sw_avatar_generated sw_renderer_gl)
endif()
