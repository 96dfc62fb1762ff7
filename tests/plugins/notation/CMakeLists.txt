# Notation systems (issue 10): SignWriting, HamNoSys and Stokoe cores, their plugins and the bridge
# between notation and postures.
if(TARGET signwright_notation_signwriting)
  file(GLOB signwriting_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/signwriting/*_test.cpp)
  list(FILTER signwriting_test_sources EXCLUDE REGEX "reference_test.cpp$")
  signwright_add_test(notation_signwriting_tests SOURCES ${signwriting_test_sources}
                      LIBS Signwright::notation_signwriting)
  # Against @sutton-signwriting/core, when the build installed it (npm) and node runs it.
  if(SIGNWRIGHT_SUTTON_AVAILABLE AND SIGNWRIGHT_NODE_EXECUTABLE)
    signwright_add_test(notation_signwriting_reference_tests
                        SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/signwriting/reference_test.cpp
                        LIBS Signwright::notation_signwriting LABELS integration)
    target_compile_definitions(notation_signwriting_reference_tests PRIVATE
      SIGNWRIGHT_NODE="${SIGNWRIGHT_NODE_EXECUTABLE}"
      SIGNWRIGHT_SUTTON_NPM_DIR="${SIGNWRIGHT_SUTTON_NPM_DIR}")
    add_dependencies(notation_signwriting_reference_tests signwright_sutton_fonts)
  endif()
endif()

if(TARGET signwright_notation_hamnosys)
  file(GLOB hamnosys_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hamnosys/*_test.cpp)
  signwright_add_test(notation_hamnosys_tests SOURCES ${hamnosys_test_sources}
                      LIBS Signwright::notation_hamnosys)
endif()

if(TARGET signwright_notation_stokoe)
  file(GLOB stokoe_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stokoe/*_test.cpp)
  signwright_add_test(notation_stokoe_tests SOURCES ${stokoe_test_sources} LIBS Signwright::notation_stokoe)
endif()

# Between notation and motion: the bridge and each system's reader and writer, on a fixture lexicon
# and on the default lexicon.
if(TARGET signwright_notation_stokoe_motion AND TARGET signwright_notation_hamnosys_motion
   AND TARGET signwright_notation_signwriting_motion)
  file(GLOB bridge_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bridge/*.cpp)
  signwright_add_test(notation_bridge_tests SOURCES ${bridge_test_sources}
                      LIBS signwright_notation_stokoe_motion signwright_notation_hamnosys_motion
                           signwright_notation_signwriting_motion)
  target_include_directories(notation_bridge_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bridge)
  # sign_notation_test.cpp compares each default sign's notations with the sign, in the lexicon
  # the build compiles from lexicon/data.
  signwright_use_default_lexicon(notation_bridge_tests)
endif()

# Drawing with the Sutton SignWriting fonts, when the build installed them.
if(TARGET signwright_notation_signwriting_draw AND SIGNWRIGHT_SUTTON_AVAILABLE)
  find_package(PNG REQUIRED)
  file(GLOB drawing_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/signwriting_drawing/*_test.cpp)
  list(FILTER drawing_test_sources EXCLUDE REGEX "reference_drawing_test.cpp$")
  signwright_add_test(notation_signwriting_drawing_tests SOURCES ${drawing_test_sources}
                      LIBS Signwright::notation_signwriting_draw PNG::PNG)
  target_compile_definitions(notation_signwriting_drawing_tests PRIVATE
    SIGNWRIGHT_SUTTON_FONTS_DIR="${SIGNWRIGHT_SIGNWRITING_DATA_DIR}/fonts")
  add_dependencies(notation_signwriting_drawing_tests signwright_sutton_fonts)
  # The layout against @sutton-signwriting/font-ttf's own, when node runs it.
  if(SIGNWRIGHT_NODE_EXECUTABLE)
    signwright_add_test(notation_signwriting_drawing_reference_tests
                        SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/signwriting_drawing/reference_drawing_test.cpp
                        LIBS Signwright::notation_signwriting_draw LABELS integration)
    target_compile_definitions(notation_signwriting_drawing_reference_tests PRIVATE
      SIGNWRIGHT_NODE="${SIGNWRIGHT_NODE_EXECUTABLE}"
      SIGNWRIGHT_SUTTON_NPM_DIR="${SIGNWRIGHT_SUTTON_NPM_DIR}"
      SIGNWRIGHT_SUTTON_FONTS_DIR="${SIGNWRIGHT_SIGNWRITING_DATA_DIR}/fonts")
    add_dependencies(notation_signwriting_drawing_reference_tests signwright_sutton_fonts)
  endif()
endif()
