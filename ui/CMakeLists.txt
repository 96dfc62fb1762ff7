# The application layer under both front ends (ui/app/CMakeLists.txt, docs/architecture.md).
add_subdirectory(app)

# The `signwright` executable: headless subcommands (ui/cli) and, later, the Qt editor.
configure_file(signwright_version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/signwright_version.hpp @ONLY)

# Each command_*.cpp registers itself; compiling them into the executable (not a static library)
# keeps their registrations from being dropped by the linker.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(signwright ${cli_sources})
target_include_directories(signwright PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(signwright PRIVATE Signwright::kernel Signwright::app)
# Optional module libraries join the executable as they appear.
foreach(module_target signwright_lexicon signwright_plugin_host signwright_devices)
  if(TARGET ${module_target})
    target_link_libraries(signwright PRIVATE ${module_target})
  endif()
endforeach()
signwright_warnings(signwright)
install(TARGETS signwright RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The editor (ui/editor/CMakeLists.txt): a module the executable loads when it opens the editor.
# The executable finds the module beside it (build tree: bin/../lib) or in the install tree, and
# loads it with dlopen only for the editor, so that headless subcommands start without Qt.
target_link_libraries(signwright PRIVATE ${CMAKE_DL_LIBS})
if(SIGNWRIGHT_BUILD_EDITOR)
  add_subdirectory(editor)
  add_dependencies(signwright signwright_editor)
  file(RELATIVE_PATH relative_editor_dir ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_PREFIX}/${SIGNWRIGHT_INSTALL_EDITOR_SUBDIR})
  target_compile_definitions(signwright PRIVATE
    SIGNWRIGHT_EDITOR_MODULE="$<TARGET_FILE_NAME:signwright_editor>"
    SIGNWRIGHT_EDITOR_RELATIVE_DIR="${relative_editor_dir}"
    SIGNWRIGHT_EDITOR_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/${SIGNWRIGHT_INSTALL_EDITOR_SUBDIR}")
endif()

# Drawing SignWriting (`signwright notation draw`) and the PNG writer of every command's images.
target_link_libraries(signwright PRIVATE signwright_notation_signwriting_draw)

# `signwright render`: camera presets and the headless OpenGL context (plugins/renderer_gl) and
# libpng for the images; the avatar and the renderer themselves are plugins, built with it.
find_package(PNG REQUIRED)
target_link_libraries(signwright PRIVATE signwright_render_core signwright_gl_headless PNG::PNG)
foreach(render_plugin sw_avatar_generated sw_avatar_gltf sw_renderer_gl)
  if(TARGET ${render_plugin})
    add_dependencies(signwright ${render_plugin})
  endif()
endforeach()
