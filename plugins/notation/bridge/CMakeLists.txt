# Between notation and motion (issue 10): the phonological description the notation systems share,
# seeding a sign's postures from it (hand shapes from the lexicon, arms by inverse kinematics) and
# describing postures in it. A static library that the notation plugins link; no plugin of its own.
if(NOT TARGET signwright_lexicon)
  return()
endif()
include(${PROJECT_SOURCE_DIR}/cmake/SignwrightNotationData.cmake)
file(GLOB bridge_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(signwright_notation_bridge STATIC ${bridge_sources})
add_library(Signwright::notation_bridge ALIAS signwright_notation_bridge)
target_include_directories(signwright_notation_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(signwright_notation_bridge PUBLIC Signwright::kernel Signwright::lexicon)
signwright_notation_data(signwright_notation_bridge ${CMAKE_CURRENT_SOURCE_DIR}/data/body_locations.json
                         signwright::notation::detail bodyLocationsJsonText)
signwright_notation_data(signwright_notation_bridge ${CMAKE_CURRENT_SOURCE_DIR}/data/non_manual.json
                         signwright::notation::detail nonManualJsonText)
signwright_warnings(signwright_notation_bridge)
