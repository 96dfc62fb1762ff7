# The editor driven through its real widgets under Xvfb (label gui). The test program starts its
# own Xvfb on a free display (-displayfd) and stops it by its pid; see gui_main.cpp.
if(NOT TARGET signwright_editor_widgets)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Test)
signwright_add_test(editor_gui_tests
  SOURCES editor_gui_test.cpp candidate_grid_gui_test.cpp write_panel_gui_test.cpp
          export_dialog_gui_test.cpp gui_main.cpp
          ${PROJECT_SOURCE_DIR}/tests/support/gui_environment.cpp
          ${PROJECT_SOURCE_DIR}/tests/support/run_command.cpp
          ${PROJECT_SOURCE_DIR}/tests/support/test_avatars.cpp
  LIBS signwright_editor_widgets Qt6::Test
  LABELS gui)
target_include_directories(editor_gui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/tests/support)
set_target_properties(editor_gui_tests PROPERTIES AUTOMOC ON)
# The export dialog's tests load the zoo's exporter (tests/kernel/plugin_host) from its folder.
target_compile_definitions(editor_gui_tests PRIVATE
                           SIGNWRIGHT_PLUGIN_ZOO_DIR="${PROJECT_BINARY_DIR}/tests/plugin_zoo"
                           SIGNWRIGHT_PLUGIN_DIR="${SIGNWRIGHT_PLUGIN_OUTPUT_DIR}")
# The tests use the real plugins and the bundled lexicon from the build tree, and the executable.
add_dependencies(editor_gui_tests signwright signwright_editor)
foreach(needed sw_input_mouse_keyboard sw_renderer_gl sw_avatar_generated signwright_default_lexicon
               sw_zoo_csv_exporter sw_zoo_stick_figure sw_avatar_gltf sw_export_gltf)
  if(TARGET ${needed})
    add_dependencies(editor_gui_tests ${needed})
  endif()
endforeach()

# The crash safety of saves and autosave: a real editor (editor_crash_child) killed at random
# moments, a few seconds in all (label gui and slow: release only, beside the other gui tests).
add_executable(editor_crash_child editor_crash_child.cpp)
target_link_libraries(editor_crash_child PRIVATE signwright_editor_widgets)
signwright_warnings(editor_crash_child)
signwright_add_test(editor_crash_tests
  SOURCES editor_crash_test.cpp gui_main.cpp ${PROJECT_SOURCE_DIR}/tests/support/gui_environment.cpp
          ${PROJECT_SOURCE_DIR}/tests/support/run_command.cpp
  LIBS signwright_editor_widgets Qt6::Test
  LABELS gui slow)
target_include_directories(editor_crash_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/tests/support)
add_dependencies(editor_crash_tests editor_crash_child)
if(TARGET signwright_default_lexicon)
  add_dependencies(editor_crash_tests signwright_default_lexicon)
endif()
