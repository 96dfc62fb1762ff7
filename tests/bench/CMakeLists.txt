# Google Benchmark programs; they are not tests. Run them from build/bin (see README).
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
# The editor's benchmarks need the editor (below).
list(FILTER bench_sources EXCLUDE REGEX "bench_(editor|candidate_grid)\\.cpp$")
# bench_avatar_file needs the avatar file library (tinygltf).
if(NOT TARGET signwright_avatar_gltf)
  list(FILTER bench_sources EXCLUDE REGEX "bench_avatar_file\\.cpp$")
endif()
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE benchmark::benchmark Signwright::kernel)
  # Every module library that exists, so a benchmark can use any of them.
  foreach(module_target signwright_lexicon signwright_app signwright_plugin_host signwright_devices
                        signwright_notation_signwriting signwright_notation_hamnosys
                        signwright_notation_stokoe)
    if(TARGET ${module_target})
      target_link_libraries(${name} PRIVATE ${module_target})
    endif()
  endforeach()
  signwright_warnings(${name})
  # The avatars' and the renderer's libraries (plugins/avatar_generated, plugins/avatar_gltf,
  # plugins/renderer_gl).
  foreach(render_target signwright_avatar_generated signwright_avatar_gltf signwright_renderer_gl
                        signwright_gl_headless)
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

# bench_notation seeds HamNoSys and SignWriting signs with the default lexicon the build compiles.
if(TARGET bench_notation AND TARGET signwright_notation_hamnosys_motion
   AND TARGET signwright_notation_signwriting_motion)
  target_link_libraries(bench_notation PRIVATE signwright_notation_hamnosys_motion
                        signwright_notation_signwriting_motion)
  signwright_use_default_lexicon(bench_notation)
endif()

# The editor under its own Xvfb, with the real widgets and plugins (as the GUI tests run it).
# bench_candidate_grid: the Write panel's candidate grid alone, the same way.
if(TARGET signwright_editor_widgets)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  foreach(editor_bench bench_editor bench_candidate_grid)
    add_executable(${editor_bench} ${editor_bench}.cpp editor_bench_main.cpp
                   ${PROJECT_SOURCE_DIR}/tests/support/gui_environment.cpp)
    target_include_directories(${editor_bench} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
    target_link_libraries(${editor_bench} PRIVATE benchmark::benchmark signwright_editor_widgets
                          Qt6::Test)
    signwright_warnings(${editor_bench})
    foreach(needed sw_input_mouse_keyboard sw_renderer_gl sw_avatar_generated
                   signwright_default_lexicon)
      if(TARGET ${needed})
        add_dependencies(${editor_bench} ${needed})
      endif()
    endforeach()
  endforeach()
endif()

# bench_export: the exporter plugins of the build, on a sentence of the bundled default lexicon.
if(TARGET bench_export)
  target_compile_definitions(bench_export PRIVATE
    SIGNWRIGHT_PLUGIN_DIR="${SIGNWRIGHT_PLUGIN_OUTPUT_DIR}"
    SIGNWRIGHT_DEFAULT_LEXICON_FILE="${SIGNWRIGHT_DEFAULT_LEXICON_FILE}")
  foreach(needed signwright_default_lexicon sw_avatar_generated sw_renderer_gl sw_export_video
                 sw_export_bvh sw_export_gltf sw_export_pose)
    if(TARGET ${needed})
      add_dependencies(bench_export ${needed})
    endif()
  endforeach()
endif()

# bench_avatar_file: the generated avatar written as VRM by the glTF exporter of the build, read
# back by the avatar file library (tests/support/test_avatars.hpp makes the file).
if(TARGET bench_avatar_file)
  target_sources(bench_avatar_file PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/test_avatars.cpp)
  target_include_directories(bench_avatar_file PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(bench_avatar_file PRIVATE
    SIGNWRIGHT_PLUGIN_DIR="${SIGNWRIGHT_PLUGIN_OUTPUT_DIR}")
  foreach(needed sw_avatar_generated sw_export_gltf)
    if(TARGET ${needed})
      add_dependencies(bench_avatar_file ${needed})
    endif()
  endforeach()
endif()
