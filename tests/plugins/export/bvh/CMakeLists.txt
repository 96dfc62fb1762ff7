# The BVH exporter (plugins/export/bvh): its writer's parts on their own; the plugin loaded from
# the build's plugin folder with the generated avatar, its files read back by the tests' own BVH
# reader (bvh_reader.hpp); and once end to end through `signwright export`.
if(TARGET sw_export_bvh)
  signwright_add_test(export_bvh_unit_tests SOURCES bvh_writer_test.cpp
    LIBS signwright_export_bvh)

  signwright_add_test(export_bvh_tests
    SOURCES bvh_export_test.cpp bvh_reader.cpp
    LIBS Signwright::plugin_host LABELS integration)
  target_compile_definitions(export_bvh_tests PRIVATE
    SIGNWRIGHT_PLUGIN_DIR="${SIGNWRIGHT_PLUGIN_OUTPUT_DIR}")
  foreach(needed sw_export_bvh sw_avatar_generated)
    if(TARGET ${needed})
      add_dependencies(export_bvh_tests ${needed})
    endif()
  endforeach()

  signwright_add_test(export_bvh_cli_tests
    SOURCES bvh_cli_test.cpp bvh_reader.cpp ${PROJECT_SOURCE_DIR}/tests/support/run_command.cpp
    LIBS glm::glm nlohmann_json::nlohmann_json LABELS integration)
  target_include_directories(export_bvh_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  add_dependencies(export_bvh_cli_tests signwright sw_export_bvh)
  foreach(needed sw_avatar_generated signwright_default_lexicon)
    if(TARGET ${needed})
      add_dependencies(export_bvh_cli_tests ${needed})
    endif()
  endforeach()
endif()
