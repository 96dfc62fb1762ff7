# SignWriting: Formal SignWriting (FSW and SWU) parsing, validation, formatting and conversion, the
# ISWA 2010 symbol set, drawing with the Sutton SignWriting fonts, and the bridge to postures
# (README.md). The core is a static library (tests, benchmarks and fuzzers use it directly);
# sw_notation_signwriting wraps it as a NotationSystem plugin.
signwright_add_notation(signwriting DATA data/iswa2010.json signwright::signwriting::detail iswa2010JsonText)

# Drawing with the Sutton SignWriting fonts (FreeType outlines and rasterisation, libpng), without
# Qt: the command line and the editor use it (draw/, include/.../drawing.hpp).
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
file(GLOB signwriting_draw_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/draw/*.cpp)
add_library(signwright_notation_signwriting_draw STATIC ${signwriting_draw_sources})
add_library(Signwright::notation_signwriting_draw ALIAS signwright_notation_signwriting_draw)
target_link_libraries(signwright_notation_signwriting_draw PUBLIC signwright_notation_signwriting
                      PRIVATE Freetype::Freetype PNG::PNG)
signwright_warnings(signwright_notation_signwriting_draw)

# The Sutton SignWriting fonts (drawing) and @sutton-signwriting/core (the tests compare this parser
# with it), both MIT, pinned by npm/package-lock.json and installed with `npm ci` into the build
# tree. The fonts are then copied into the plugin's data folder (fonts/ beside the plugin library).
option(SIGNWRIGHT_SUTTON_NPM "Install the Sutton SignWriting fonts and reference package with npm" ON)
find_program(SIGNWRIGHT_NPM_EXECUTABLE npm)
find_program(SIGNWRIGHT_NODE_EXECUTABLE NAMES node nodejs)
set(SIGNWRIGHT_SUTTON_NPM_DIR ${PROJECT_BINARY_DIR}/npm/sutton CACHE INTERNAL "npm prefix of the Sutton packages")
set(SIGNWRIGHT_SIGNWRITING_DATA_DIR ${SIGNWRIGHT_PLUGIN_OUTPUT_DIR}/sw_notation_signwriting
    CACHE INTERNAL "Data folder of the SignWriting plugin in the build tree")
set(sutton_fonts SuttonSignWritingLine.ttf SuttonSignWritingFill.ttf SuttonSignWritingOneD.ttf)
if(SIGNWRIGHT_SUTTON_NPM AND SIGNWRIGHT_NPM_EXECUTABLE)
  set(npm_dir ${SIGNWRIGHT_SUTTON_NPM_DIR})
  set(npm_stamp ${npm_dir}/node_modules/.signwright-installed)
  set(font_source ${npm_dir}/node_modules/@sutton-signwriting/font-ttf/font)
  set(font_outputs)
  foreach(font ${sutton_fonts})
    list(APPEND font_outputs ${SIGNWRIGHT_SIGNWRITING_DATA_DIR}/fonts/${font})
  endforeach()
  add_custom_command(OUTPUT ${npm_stamp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${npm_dir}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/npm/package.json
            ${CMAKE_CURRENT_SOURCE_DIR}/npm/package-lock.json ${npm_dir}/
    COMMAND ${SIGNWRIGHT_NPM_EXECUTABLE} ci --prefix ${npm_dir} --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${npm_stamp}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/npm/package.json ${CMAKE_CURRENT_SOURCE_DIR}/npm/package-lock.json
    COMMENT "npm ci: Sutton SignWriting fonts and core"
    VERBATIM)
  add_custom_command(OUTPUT ${font_outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SIGNWRIGHT_SIGNWRITING_DATA_DIR}/fonts
    COMMAND ${CMAKE_COMMAND} -E copy ${font_source}/SuttonSignWritingLine.ttf
            ${font_source}/SuttonSignWritingFill.ttf ${font_source}/SuttonSignWritingOneD.ttf
            ${npm_dir}/node_modules/@sutton-signwriting/font-ttf/LICENSE
            ${SIGNWRIGHT_SIGNWRITING_DATA_DIR}/fonts/
    DEPENDS ${npm_stamp}
    COMMENT "Sutton SignWriting fonts into the plugin's data folder"
    VERBATIM)
  add_custom_target(signwright_sutton_fonts ALL DEPENDS ${font_outputs})
  install(FILES ${font_outputs} DESTINATION ${CMAKE_INSTALL_LIBDIR}/signwright/plugins/sw_notation_signwriting/fonts)
  set(SIGNWRIGHT_SUTTON_AVAILABLE ON CACHE INTERNAL "The Sutton npm packages are installed by the build")
else()
  message(STATUS "SignWriting: npm not found or SIGNWRIGHT_SUTTON_NPM=OFF; no Sutton fonts (no drawing)")
  set(SIGNWRIGHT_SUTTON_AVAILABLE OFF CACHE INTERNAL "The Sutton npm packages are installed by the build")
endif()

# Every ISWA 2010 hand base as finger states (data/iswa2010_hands.json, motion/hand_shapes.cpp):
# the seed's hand shape when the lexicon has none with the symbol's base.
if(TARGET signwright_notation_signwriting_motion)
  signwright_notation_data(signwright_notation_signwriting_motion
                           ${CMAKE_CURRENT_SOURCE_DIR}/data/iswa2010_hands.json
                           signwright::signwriting::detail iswa2010HandsJsonText)
endif()
