find_package(SQLite3 REQUIRED)  # to write a lexicon as an older version did
file(GLOB cli_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# Drawing SignWriting needs the Sutton fonts the build installs with npm.
if(NOT SIGNWRIGHT_SUTTON_AVAILABLE)
  list(FILTER cli_test_sources EXCLUDE REGEX "notation_draw_test.cpp$")
endif()
# The tests that draw with OpenGL are a program of their own (label render, left out of the
# sanitizer run like the other render tests).
list(FILTER cli_test_sources EXCLUDE REGEX "_render_test.cpp$")
signwright_add_test(cli_tests SOURCES ${cli_test_sources}
                    ${PROJECT_SOURCE_DIR}/tests/support/run_command.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/round_trip_documents.cpp
                    LIBS Signwright::kernel SQLite::SQLite3 LABELS integration)
target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/tests/support)
add_dependencies(cli_tests signwright)
foreach(needed sw_notation_signwriting sw_notation_hamnosys sw_notation_stokoe sw_device_5dt
               sw_avatar_generated sw_avatar_gltf sw_export_gltf
               signwright_default_lexicon signwright_sutton_fonts signwright_plugin_zoo)
  if(TARGET ${needed})
    add_dependencies(cli_tests ${needed})
  endif()
endforeach()

# `signwright render` as a reader of every document of the round trip, and the examples of
# README.md and docs/ (some of which render).
file(GLOB cli_render_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_render_test.cpp)
signwright_add_test(cli_render_tests SOURCES ${cli_render_test_sources}
                    ${PROJECT_SOURCE_DIR}/tests/support/run_command.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/round_trip_documents.cpp
                    LIBS Signwright::kernel LABELS render)
target_include_directories(cli_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/tests/support)
add_dependencies(cli_render_tests signwright)
foreach(needed sw_notation_signwriting sw_notation_hamnosys sw_notation_stokoe sw_device_5dt
               sw_device_opengloves sw_avatar_generated sw_avatar_gltf sw_export_gltf sw_renderer_gl
               signwright_default_lexicon
               signwright_sutton_fonts signwright_plugin_zoo)
  if(TARGET ${needed})
    add_dependencies(cli_render_tests ${needed})
  endif()
endforeach()

# The lexicon commands on a shared lexicon: one PostgreSQL server for the program, so one CTest
# test.
find_package(PostgreSQL REQUIRED)
signwright_add_test(cli_shared_lexicon_tests
                    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/shared_lexicon_postgres.cpp
                    ${PROJECT_SOURCE_DIR}/tests/support/run_command.cpp
                    ${PROJECT_SOURCE_DIR}/tests/support/postgres_server.cpp
                    LIBS Signwright::kernel PostgreSQL::PostgreSQL LABELS integration WHOLE)
target_include_directories(cli_shared_lexicon_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
add_dependencies(cli_shared_lexicon_tests signwright signwright_default_lexicon)
