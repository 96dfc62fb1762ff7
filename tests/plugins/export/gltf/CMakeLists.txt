# The glTF exporter (plugins/export/gltf) loaded from bin/plugins with the generated avatar; its
# files read back by two readers Signwright did not write: the Khronos glTF validator (node, the
# npm test readers) and tinygltf (Debian's libtinygltf-dev).
find_package(TinyGLTF QUIET)
if(NOT TinyGLTF_FOUND)
  message(WARNING "tinygltf not found (libtinygltf-dev): the glTF exporter's tests are not built")
  return()
endif()
signwright_add_test(export_gltf_tests
  SOURCES gltf_export_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/test_avatars.cpp
  LIBS Signwright::plugin_host TinyGLTF::TinyGLTF LABELS integration)
target_include_directories(export_gltf_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(export_gltf_tests PRIVATE
  SIGNWRIGHT_PLUGIN_DIR="${SIGNWRIGHT_PLUGIN_OUTPUT_DIR}"
  GLTF_VALIDATE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.js"
  READ_VRM_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/read_vrm.mjs")
add_dependencies(export_gltf_tests sw_export_gltf sw_avatar_generated)
if(TARGET signwright_test_readers)
  add_dependencies(export_gltf_tests signwright_test_readers)
endif()
