find_package(SQLite3 REQUIRED)  # to write a lexicon as an older version did
file(GLOB cli_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# Drawing SignWriting needs the Sutton fonts the build installs with npm.
if(NOT SIGNWRIGHT_SUTTON_AVAILABLE)
  list(FILTER cli_test_sources EXCLUDE REGEX "notation_draw_test.cpp$")
endif()
signwright_add_test(cli_tests SOURCES ${cli_test_sources} ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cpp
                    LIBS Signwright::kernel SQLite::SQLite3 LABELS integration)
target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(cli_tests signwright)
foreach(needed sw_notation_signwriting sw_notation_hamnosys signwright_sutton_fonts)
  if(TARGET ${needed})
    add_dependencies(cli_tests ${needed})
  endif()
endforeach()
