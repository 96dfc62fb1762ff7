# The video exporter (README.md): MP4 (H.264), WebM (VP9), GIF and PNG sequences from the frames
# the host renders, through FFmpeg's libraries and libpng. signwright_export_video is the plain
# library (the tests and the benchmark link it); sw_export_video wraps it as the Exporter plugin.
find_package(PkgConfig REQUIRED)
pkg_check_modules(export_video_libav REQUIRED IMPORTED_TARGET
  libavcodec libavformat libavutil libswscale)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

add_library(signwright_export_video STATIC
  src/frame_pattern.cpp
  src/gif_palette.cpp
  src/libav_writer.cpp
  src/png_sequence.cpp
  src/threaded_sink.cpp
  src/video_kinds.cpp)
target_include_directories(signwright_export_video PUBLIC include PRIVATE src)
signwright_plugin_settings(signwright_export_video)
target_link_libraries(signwright_export_video
  PUBLIC Signwright::kernel
  PRIVATE PkgConfig::export_video_libav PNG::PNG ZLIB::ZLIB Threads::Threads)

signwright_add_plugin(sw_export_video
  SOURCES src/plugin_export.cpp
  METADATA ${CMAKE_CURRENT_SOURCE_DIR}/sw_export_video.json
  LIBS signwright_export_video)
