# The video exporter (plugins/export/video). Unit: the frame name patterns, the GIF palette, the
# threaded sink. Integration: the plugin loaded through the PluginRegistry from the build's plugin
# folder, and `signwright export` drawing a sign of the bundled lexicon (label render: it draws
# with OpenGL); the files are read back with FFmpeg's command line tools (ffprobe, ffmpeg), which
# Signwright did not write; without them those tests are skipped with the reason.
if(TARGET signwright_export_video)
  signwright_add_test(export_video_tests
    SOURCES frame_pattern_test.cpp gif_palette_test.cpp threaded_sink_test.cpp
    LIBS signwright_export_video LABELS unit)

  find_program(SIGNWRIGHT_FFPROBE ffprobe)
  find_program(SIGNWRIGHT_FFMPEG ffmpeg)
  if(NOT SIGNWRIGHT_FFPROBE OR NOT SIGNWRIGHT_FFMPEG)
    set(SIGNWRIGHT_FFPROBE "")
    set(SIGNWRIGHT_FFMPEG "")
  endif()
  add_library(export_video_readers STATIC video_readers.cpp)
  target_link_libraries(export_video_readers PUBLIC nlohmann_json::nlohmann_json)
  target_compile_definitions(export_video_readers PRIVATE
    SIGNWRIGHT_FFPROBE="${SIGNWRIGHT_FFPROBE}"
    SIGNWRIGHT_FFMPEG="${SIGNWRIGHT_FFMPEG}")
  signwright_warnings(export_video_readers)

  signwright_add_test(export_video_integration_tests
    SOURCES video_export_test.cpp
    LIBS Signwright::plugin_host export_video_readers LABELS integration)
  target_compile_definitions(export_video_integration_tests PRIVATE
    SIGNWRIGHT_PLUGIN_DIR="${SIGNWRIGHT_PLUGIN_OUTPUT_DIR}")
  add_dependencies(export_video_integration_tests sw_export_video)

  signwright_add_test(export_video_command_tests
    SOURCES export_command_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/run_command.cpp
    LIBS Signwright::kernel export_video_readers LABELS render)
  target_include_directories(export_video_command_tests PRIVATE
    ${PROJECT_SOURCE_DIR}/tests/support)
  add_dependencies(export_video_command_tests signwright sw_export_video)
  foreach(needed sw_avatar_generated sw_renderer_gl signwright_default_lexicon)
    if(TARGET ${needed})
      add_dependencies(export_video_command_tests ${needed})
    endif()
  endforeach()
endif()
