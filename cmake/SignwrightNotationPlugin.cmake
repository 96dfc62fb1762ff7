# A notation system in the layout every folder of plugins/notation has (plugins/notation/README.md):
#
#   signwright_add_notation(<system> DATA <file.json> <namespace> <function>)
#
# in plugins/notation/<system>/ makes
#   signwright_notation_<system> (alias Signwright::notation_<system>)  the core library, a static
#       library of src/*.cpp with include/ public, on the kernel, with the data file embedded as
#       `std::string_view <namespace>::<function>()` (SignwrightNotationData.cmake); tests,
#       benchmarks and fuzzers link it directly;
# and, when the bridge is built (it needs the lexicon's hand configurations),
#   signwright_notation_<system>_motion  the bridge to postures: motion/*.cpp on the core library
#       and Signwright::notation_bridge;
#   sw_notation_<system>  the NotationSystem plugin, plugin/<system>_plugin.cpp with its metadata
#       plugin/sw_notation_<system>.json, on the motion library.
# The caller adds what else the core needs (generated sources, other libraries) to the targets.
include(${CMAKE_CURRENT_LIST_DIR}/SignwrightNotationData.cmake)

function(signwright_add_notation system)
  cmake_parse_arguments(ARG "" "" "DATA" ${ARGN})
  list(LENGTH ARG_DATA data_arguments)
  if(NOT data_arguments EQUAL 3)
    message(FATAL_ERROR "signwright_add_notation(${system}): DATA <file.json> <namespace> <function>")
  endif()
  list(GET ARG_DATA 0 data_file)
  list(GET ARG_DATA 1 data_namespace)
  list(GET ARG_DATA 2 data_function)
  set(dir ${CMAKE_CURRENT_SOURCE_DIR})
  set(core signwright_notation_${system})

  file(GLOB core_sources CONFIGURE_DEPENDS ${dir}/src/*.cpp)
  add_library(${core} STATIC ${core_sources})
  add_library(Signwright::notation_${system} ALIAS ${core})
  target_include_directories(${core} PUBLIC ${dir}/include)
  target_link_libraries(${core} PUBLIC Signwright::kernel)
  signwright_notation_data(${core} ${dir}/${data_file} ${data_namespace} ${data_function})
  signwright_warnings(${core})

  if(NOT TARGET signwright_notation_bridge)
    return()
  endif()
  file(GLOB motion_sources CONFIGURE_DEPENDS ${dir}/motion/*.cpp)
  add_library(${core}_motion STATIC ${motion_sources})
  target_link_libraries(${core}_motion PUBLIC ${core} Signwright::notation_bridge)
  signwright_warnings(${core}_motion)
  signwright_add_plugin(sw_notation_${system} SOURCES ${dir}/plugin/${system}_plugin.cpp
                        METADATA ${dir}/plugin/sw_notation_${system}.json
                        LIBS ${core}_motion)
endfunction()
