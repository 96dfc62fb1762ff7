# The generated avatar: a body model built by code from the canonical body (README.md).
# signwright_avatar_generated is the plain library (tests and benchmarks link it directly);
# sw_avatar_generated wraps it as the BodyModel plugin.
include(${PROJECT_SOURCE_DIR}/cmake/SignwrightEmbedFile.cmake)

add_library(signwright_avatar_generated STATIC
  src/avatar_rig.cpp
  src/body_plan.cpp
  src/character_pool.cpp
  src/face_rig.cpp
  src/generated_avatar.cpp
  src/mesh_attributes.cpp
  src/mesh_simplify.cpp
  src/signed_distance.cpp
  src/surface_nets.cpp)
signwright_embed_file(signwright_avatar_generated ${CMAKE_CURRENT_SOURCE_DIR}/data/characters.json
  signwright::avatar embeddedCharacterPool)
signwright_embed_file(signwright_avatar_generated ${CMAKE_CURRENT_SOURCE_DIR}/data/face_rig.json
  signwright::avatar embeddedFaceRig)
target_include_directories(signwright_avatar_generated
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(signwright_avatar_generated PUBLIC Signwright::kernel PRIVATE Threads::Threads)
signwright_warnings(signwright_avatar_generated)

if(COMMAND signwright_add_plugin)
  signwright_add_plugin(sw_avatar_generated
    SOURCES src/plugin_export.cpp
    METADATA ${CMAKE_CURRENT_SOURCE_DIR}/sw_avatar_generated.json
    LIBS signwright_avatar_generated)
  target_include_directories(sw_avatar_generated PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
endif()
