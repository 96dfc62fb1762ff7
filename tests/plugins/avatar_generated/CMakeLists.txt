# The generated avatar (plugins/avatar_generated), and the parts of the renderer that need no GL
# (signwright_render_core: camera presets, posed normals, the outline's contours), which are
# tested on the avatar.
signwright_add_test(avatar_generated_tests
  SOURCES generated_avatar_test.cpp camera_presets_test.cpp contours_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/support/avatar_test_support.cpp
  LIBS signwright_avatar_generated signwright_render_core LABELS unit)
target_include_directories(avatar_generated_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
