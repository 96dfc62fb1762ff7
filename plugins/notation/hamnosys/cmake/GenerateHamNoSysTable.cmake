# Reads the HamNoSys 4 symbol table out of hamnosys.sty (HamNoSys4TeX, vendored unmodified in
# data/) and writes it as a C++ table: every \DeclareTextCommand{\hamNAME}{TU}{...{\char "XXXX}}
# line is one symbol (TeX name, code point), and every \equal{#1}{hamfinger23}}{\hamfingertwothree}
# line maps a SiGML element name spelled with digits to its TeX name.
#
#   cmake -DSTY=hamnosys.sty -DOUTPUT=hamnosys_table.inc -P GenerateHamNoSysTable.cmake
if(NOT STY OR NOT OUTPUT)
  message(FATAL_ERROR "GenerateHamNoSysTable.cmake: set STY and OUTPUT")
endif()
file(STRINGS "${STY}" lines)
set(symbols "")
set(aliases "")
set(count 0)
foreach(line IN LISTS lines)
  if(line MATCHES "^\\\\DeclareTextCommand\\{\\\\(ham[a-zA-Z]+)\\}\\{TU\\}\\{\\\\texthamnosys\\{\\\\char \"([0-9A-Fa-f]+)\\}\\}")
    string(APPEND symbols "    {\"${CMAKE_MATCH_1}\", 0x${CMAKE_MATCH_2}},\n")
    math(EXPR count "${count} + 1")
  elseif(line MATCHES "\\\\equal\\{#1\\}\\{(ham[a-z0-9]+)\\}\\}\\{\\\\(ham[a-z]+)\\}")
    string(APPEND aliases "    {\"${CMAKE_MATCH_1}\", \"${CMAKE_MATCH_2}\"},\n")
  endif()
endforeach()
if(count LESS 200)
  message(FATAL_ERROR "GenerateHamNoSysTable.cmake: only ${count} symbols in ${STY}")
endif()
get_filename_component(sty_name "${STY}" NAME)
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${sty_name} by GenerateHamNoSysTable.cmake. Do not edit.\n"
  "// {TeX name, code point}: ${count} symbols.\n"
  "#define SIGNWRIGHT_HAMNOSYS_SYMBOLS \\\n  {\\\n")
string(REPLACE "\n" " \\\n" symbols_macro "${symbols}")
string(REPLACE "\n" " \\\n" aliases_macro "${aliases}")
file(APPEND "${OUTPUT}.tmp" "${symbols_macro}  }\n\n// {SiGML name, TeX name}\n#define SIGNWRIGHT_HAMNOSYS_SIGML_ALIASES \\\n  {\\\n${aliases_macro}  }\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
