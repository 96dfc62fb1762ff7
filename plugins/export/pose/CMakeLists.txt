# The pose-format exporter (README.md): the plain library signwright_export_pose (tests and the
# benchmark link it) and the plugin sw_export_pose around it.
include(${PROJECT_SOURCE_DIR}/cmake/SignwrightEmbedFile.cmake)

add_library(signwright_export_pose STATIC src/landmarks.cpp src/pose_exporter.cpp src/pose_file.cpp)
signwright_embed_file(signwright_export_pose ${CMAKE_CURRENT_SOURCE_DIR}/data/mediapipe_face.json
  signwright::exporting::pose embeddedMediapipeFace)
target_include_directories(signwright_export_pose PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
signwright_plugin_settings(signwright_export_pose)
target_link_libraries(signwright_export_pose PUBLIC Signwright::kernel PRIVATE Signwright::export_common)

signwright_add_plugin(sw_export_pose
  SOURCES src/plugin_export.cpp
  METADATA ${CMAKE_CURRENT_SOURCE_DIR}/sw_export_pose.json
  LIBS signwright_export_pose)
