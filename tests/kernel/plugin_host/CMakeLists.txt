# The plugin host's tests (kernel/plugin_host). The zoo of tiny plugins (zoo/) is built into a
# test-only folder, build/tests/plugin_zoo, never into bin/plugins, so `signwright plugins` lists
# only real plugins.
include(${PROJECT_SOURCE_DIR}/cmake/SignwrightPlugin.cmake)

set(zoo_source ${CMAKE_CURRENT_SOURCE_DIR}/zoo)
set(zoo_dir ${PROJECT_BINARY_DIR}/tests/plugin_zoo)
set(zoo_targets)

# Code compiled once and linked into several zoo plugins that differ only in their metadata.
foreach(objects stick_body_model flex_notation)
  add_library(zoo_${objects}_objects OBJECT ${zoo_source}/${objects}.cpp)
  signwright_plugin_settings(zoo_${objects}_objects)
endforeach()

# zoo_plugin(<name> <metadata.json> <source or $<TARGET_OBJECTS:...>>)
function(zoo_plugin name metadata source)
  signwright_add_plugin(${name} SOURCES ${source} METADATA ${zoo_source}/${metadata}
                        OUTPUT_DIRECTORY ${zoo_dir} NO_INSTALL)
  set(zoo_targets ${zoo_targets} ${name} PARENT_SCOPE)
endfunction()

set(stick $<TARGET_OBJECTS:zoo_stick_body_model_objects>)
set(flex $<TARGET_OBJECTS:zoo_flex_notation_objects>)
# One valid plugin per interface.
zoo_plugin(sw_zoo_stick_figure stick_body_model.json ${stick})
zoo_plugin(sw_zoo_dots_renderer dots_renderer.json ${zoo_source}/dots_renderer.cpp)
zoo_plugin(sw_zoo_flex_notation flex_notation.json ${flex})
zoo_plugin(sw_zoo_simulated_glove simulated_glove.json ${zoo_source}/simulated_glove.cpp)
zoo_plugin(sw_zoo_csv_exporter csv_exporter.json ${zoo_source}/csv_exporter.cpp)
zoo_plugin(sw_zoo_csv_importer csv_importer.json ${zoo_source}/csv_importer.cpp)
# One for each way of being refused.
zoo_plugin(sw_zoo_wrong_abi wrong_abi.json ${zoo_source}/wrong_abi.cpp)
zoo_plugin(sw_zoo_wrong_interface_version wrong_interface_version.json
           ${zoo_source}/wrong_interface_version.cpp)
zoo_plugin(sw_zoo_kind_mismatch kind_mismatch.json ${stick})
zoo_plugin(sw_zoo_no_factory no_factory.json ${zoo_source}/no_factory.cpp)
zoo_plugin(sw_zoo_factory_fails factory_fails.json ${zoo_source}/factory_fails.cpp)
zoo_plugin(sw_zoo_factory_throws factory_throws.json ${zoo_source}/factory_throws.cpp)
zoo_plugin(sw_zoo_twin_a twin_a.json ${flex})
zoo_plugin(sw_zoo_twin_b twin_b.json ${flex})
zoo_plugin(sw_zoo_missing_dependency missing_dependency.json ${flex})
zoo_plugin(sw_zoo_needs_refused needs_refused.json ${flex})
zoo_plugin(sw_zoo_cycle_a cycle_a.json ${flex})
zoo_plugin(sw_zoo_cycle_b cycle_b.json ${flex})
zoo_plugin(sw_zoo_not_a_plugin not_a_plugin.json ${zoo_source}/not_a_plugin.cpp)
zoo_plugin(sw_zoo_broken_metadata broken_metadata.json ${flex})
zoo_plugin(sw_zoo_bad_metadata bad_metadata.json ${flex})
# A library without metadata, metadata without a library, and a text file named like a library.
add_library(sw_zoo_orphan MODULE ${zoo_source}/not_a_plugin.cpp)
set_target_properties(sw_zoo_orphan PROPERTIES PREFIX "" SUFFIX ".so" LIBRARY_OUTPUT_DIRECTORY ${zoo_dir})
signwright_warnings(sw_zoo_orphan)
set(zoo_copies)
foreach(copy "ghost.json:sw_zoo_ghost.json" "garbage.json:sw_zoo_garbage.json"
             "garbage.so.txt:sw_zoo_garbage.so")
  string(REPLACE ":" ";" pair ${copy})
  list(GET pair 0 from)
  list(GET pair 1 to)
  add_custom_command(OUTPUT ${zoo_dir}/${to}
    COMMAND ${CMAKE_COMMAND} -E copy ${zoo_source}/${from} ${zoo_dir}/${to}
    DEPENDS ${zoo_source}/${from} VERBATIM)
  list(APPEND zoo_copies ${zoo_dir}/${to})
endforeach()
add_custom_target(signwright_plugin_zoo DEPENDS ${zoo_copies})
add_dependencies(signwright_plugin_zoo ${zoo_targets} sw_zoo_orphan)

set(zoo_definitions SIGNWRIGHT_PLUGIN_ZOO_DIR="${zoo_dir}"
    SIGNWRIGHT_ZOO_SOURCE_DIR="${zoo_source}"
    SIGNWRIGHT_INSTALL_PLUGIN_SUBDIR="${SIGNWRIGHT_INSTALL_PLUGIN_SUBDIR}")

# The interfaces' checks, the metadata reader and the search path: no shared library involved.
signwright_add_test(plugin_interface_tests
  SOURCES interface_checks_test.cpp plugin_metadata_test.cpp search_path_test.cpp
          elf_check_test.cpp
  LIBS Signwright::plugin_host LABELS unit)
target_compile_definitions(plugin_interface_tests PRIVATE ${zoo_definitions})

# The host against the real zoo of shared libraries.
signwright_add_test(plugin_zoo_tests
  SOURCES zoo_states_test.cpp zoo_plugins_test.cpp zoo_lifetime_test.cpp zoo_test_support.cpp
  LIBS Signwright::plugin_host ${CMAKE_DL_LIBS} LABELS integration)
target_compile_definitions(plugin_zoo_tests PRIVATE ${zoo_definitions})
add_dependencies(plugin_zoo_tests signwright_plugin_zoo)

# `signwright plugins` run as a real process.
signwright_add_test(plugins_command_tests
  SOURCES plugins_command_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/run_command.cpp
  LIBS Signwright::kernel LABELS integration)
target_include_directories(plugins_command_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(plugins_command_tests PRIVATE ${zoo_definitions})
add_dependencies(plugins_command_tests signwright signwright_plugin_zoo)
