# Avatars from files: glTF 2.0 and VRM humanoids, retargeted (README.md).
# signwright_avatar_gltf is the plain library (tests and benchmarks link it directly);
# sw_avatar_gltf wraps it as the BodyModel plugin. Files are read with Debian's tinygltf.
find_package(TinyGLTF QUIET)
if(NOT TinyGLTF_FOUND)
  message(WARNING "tinygltf not found (libtinygltf-dev): the avatar file plugin is not built")
  return()
endif()

include(${PROJECT_SOURCE_DIR}/cmake/SignwrightEmbedFile.cmake)

add_library(signwright_avatar_gltf STATIC
  src/avatar_face.cpp
  src/gltf_avatar.cpp
  src/gltf_scene.cpp
  src/humanoid_map.cpp
  src/retarget.cpp
  src/simplify.cpp)
signwright_embed_file(signwright_avatar_gltf ${CMAKE_CURRENT_SOURCE_DIR}/data/face_map.json
  signwright::avatar embeddedFaceMap)
target_include_directories(signwright_avatar_gltf
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(signwright_avatar_gltf PUBLIC Signwright::kernel PRIVATE TinyGLTF::TinyGLTF)
set_target_properties(signwright_avatar_gltf PROPERTIES POSITION_INDEPENDENT_CODE ON)
signwright_warnings(signwright_avatar_gltf)

if(COMMAND signwright_add_plugin)
  signwright_add_plugin(sw_avatar_gltf
    SOURCES src/plugin_export.cpp
    METADATA ${CMAKE_CURRENT_SOURCE_DIR}/sw_avatar_gltf.json
    LIBS signwright_avatar_gltf)
endif()
