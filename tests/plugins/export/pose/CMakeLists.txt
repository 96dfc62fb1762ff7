# The pose-format exporter (plugins/export/pose): loaded through the plugin registry from the
# build's plugin folder with the generated avatar (and the zoo's stick figure, a body model
# without a head), its files read back by the npm pose-format reader (read_pose.mjs, run with
# node).
signwright_add_test(export_pose_tests
  SOURCES pose_export_test.cpp
  LIBS signwright_export_pose Signwright::plugin_host LABELS integration)
target_compile_definitions(export_pose_tests PRIVATE
  SIGNWRIGHT_PLUGIN_DIR="${SIGNWRIGHT_PLUGIN_OUTPUT_DIR}"
  SIGNWRIGHT_PLUGIN_ZOO_DIR="${PROJECT_BINARY_DIR}/tests/plugin_zoo"
  SIGNWRIGHT_POSE_READER_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/read_pose.mjs")
add_dependencies(export_pose_tests sw_export_pose sw_avatar_generated)
foreach(needed sw_zoo_stick_figure signwright_test_readers)
  if(TARGET ${needed})
    add_dependencies(export_pose_tests ${needed})
  endif()
endforeach()
