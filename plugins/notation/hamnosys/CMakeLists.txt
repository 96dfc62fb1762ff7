# HamNoSys 4 (+ SiGML): the symbol inventory read out of the vendored hamnosys.sty at build time,
# a parser into structure with positioned errors, H-SiGML reading and writing, and the bridge to
# postures (README.md). The core is a static library (tests, benchmarks and fuzzers use it
# directly); sw_notation_hamnosys wraps it as a NotationSystem plugin.
signwright_add_notation(hamnosys DATA data/hamnosys_groups.json signwright::hamnosys::detail groupsJsonText)

# The symbol table, generated from hamnosys.sty into the core library's private includes.
set(hamnosys_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(OUTPUT ${hamnosys_generated}/hamnosys_table.inc
  COMMAND ${CMAKE_COMMAND} -DSTY=${CMAKE_CURRENT_SOURCE_DIR}/data/hamnosys.sty
          -DOUTPUT=${hamnosys_generated}/hamnosys_table.inc
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/GenerateHamNoSysTable.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/hamnosys.sty
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/GenerateHamNoSysTable.cmake
  COMMENT "HamNoSys symbol table from hamnosys.sty"
  VERBATIM)
target_sources(signwright_notation_hamnosys PRIVATE ${hamnosys_generated}/hamnosys_table.inc)
target_include_directories(signwright_notation_hamnosys PRIVATE ${hamnosys_generated})

# The gestural SiGML vocabulary (data/gestural_sigml.json), embedded like the groups.
signwright_notation_data(signwright_notation_hamnosys ${CMAKE_CURRENT_SOURCE_DIR}/data/gestural_sigml.json
                         signwright::hamnosys::detail gesturalSigmlJsonText)
