# Test suites mirror the source tree (tests/kernel/plugin_host tests kernel/plugin_host,
# tests/ui/cli tests ui/cli, ...); support/ holds the helpers of more than one folder;
# architecture/, bench/ and fuzz/ cut across the tree. CTest labels: unit, integration, gui,
# render, device, slow.
find_package(GTest REQUIRED)
include(GoogleTest)

# signwright_add_test(<name> SOURCES ... [LIBS ...] [LABELS label])
# One label per suite: gtest_discover_tests passes PROPERTIES on as key-value pairs, so a second
# label would be read as a property name (and `ctest -LE render` would miss the suite).
# One executable per suite; each TEST becomes a CTest test carrying the labels.
function(signwright_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main GTest::gmock ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    SIGNWRIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SIGNWRIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    SIGNWRIGHT_EXECUTABLE="$<TARGET_FILE:signwright>")
  signwright_warnings(${name})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

# The folders of tests/ that have a CMakeLists.txt, except bench (below). A folder without one
# only groups others (tests/plugins: one folder per plugin; tests/ui: app, cli, editor), and its
# subfolders are added the same way; a folder with one adds its own subfolders
# (tests/kernel/plugin_host, tests/ui/editor/gui).
function(signwright_add_test_folders under)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
       ${CMAKE_CURRENT_SOURCE_DIR}/${under}*)
  foreach(child ${children})
    if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child} OR child STREQUAL "bench")
      continue()
    endif()
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
      add_subdirectory(${child})
    else()
      signwright_add_test_folders(${child}/)
    endif()
  endforeach()
endfunction()

signwright_add_test_folders("")

if(SIGNWRIGHT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
