# Google Benchmark programs; they are not tests. Run them from build/bin (see README).
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
# The editor's benchmark needs the editor (below).
list(FILTER bench_sources EXCLUDE REGEX "bench_editor\\.cpp$")
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE benchmark::benchmark Signwright::kernel)
  # Every module library that exists, so a benchmark can use any of them.
  foreach(module_target signwright_lexicon signwright_plugin_host signwright_devices
                        signwright_notation_signwriting signwright_notation_hamnosys
                        signwright_notation_stokoe)
    if(TARGET ${module_target})
      target_link_libraries(${name} PRIVATE ${module_target})
    endif()
  endforeach()
  signwright_warnings(${name})
  # The avatar and the renderer's libraries (plugins/avatar_generated, plugins/renderer_gl).
  foreach(render_target signwright_avatar_generated signwright_renderer_gl signwright_gl_headless)
    if(TARGET ${render_target})
      target_link_libraries(${name} PRIVATE ${render_target})
    endif()
  endforeach()
endforeach()

# bench_notation draws with the Sutton fonts when the build installed them.
if(TARGET bench_notation AND TARGET signwright_notation_signwriting_draw AND SIGNWRIGHT_SUTTON_AVAILABLE)
  target_link_libraries(bench_notation PRIVATE signwright_notation_signwriting_draw)
  target_compile_definitions(bench_notation PRIVATE
    SIGNWRIGHT_SUTTON_FONTS_DIR="${SIGNWRIGHT_SIGNWRITING_DATA_DIR}/fonts")
  add_dependencies(bench_notation signwright_sutton_fonts)
endif()

# The editor under its own Xvfb, with the real widgets and plugins (as the GUI tests run it).
if(TARGET signwright_editor_widgets)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  add_executable(bench_editor bench_editor.cpp
                 ${PROJECT_SOURCE_DIR}/tests/support/gui_environment.cpp)
  target_include_directories(bench_editor PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(bench_editor PRIVATE benchmark::benchmark signwright_editor_widgets Qt6::Test)
  signwright_warnings(bench_editor)
  foreach(needed sw_input_mouse_keyboard sw_renderer_gl sw_avatar_generated signwright_default_lexicon)
    if(TARGET ${needed})
      add_dependencies(bench_editor ${needed})
    endif()
  endforeach()
endif()
