# The BVH exporter (README.md): the canonical body's joints and motion as a Biovision Hierarchy
# file. signwright_export_bvh is the plain library (tests and benchmarks link it directly);
# sw_export_bvh wraps it as the Exporter plugin. data/bvh_joints.json (the joints, End Sites and
# Mixamo names) is embedded at build time.
include(${PROJECT_SOURCE_DIR}/cmake/SignwrightEmbedFile.cmake)

add_library(signwright_export_bvh STATIC src/bvh_writer.cpp)
signwright_embed_file(signwright_export_bvh ${CMAKE_CURRENT_SOURCE_DIR}/data/bvh_joints.json
  signwright::exporting::bvh bundledJointMapJson)
target_include_directories(signwright_export_bvh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
signwright_plugin_settings(signwright_export_bvh)
target_link_libraries(signwright_export_bvh PUBLIC Signwright::kernel Signwright::export_common)

signwright_add_plugin(sw_export_bvh
  SOURCES src/plugin_export.cpp
  METADATA ${CMAKE_CURRENT_SOURCE_DIR}/sw_export_bvh.json
  LIBS signwright_export_bvh)
