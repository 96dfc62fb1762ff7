# The BVH exporter (README.md): the canonical body's joints and motion as a Biovision Hierarchy
# file. data/bvh_joints.json (the joints, End Sites and Mixamo names) is embedded at build time.
include(${PROJECT_SOURCE_DIR}/cmake/SignwrightEmbedFile.cmake)

signwright_add_plugin(sw_export_bvh
  SOURCES src/plugin_export.cpp src/bvh_writer.cpp
  METADATA ${CMAKE_CURRENT_SOURCE_DIR}/sw_export_bvh.json
  LIBS Signwright::export_common)
signwright_embed_file(sw_export_bvh ${CMAKE_CURRENT_SOURCE_DIR}/data/bvh_joints.json
  signwright::exporting::bvh bundledJointMapJson)
