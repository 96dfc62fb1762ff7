# Test suites mirror the source tree (tests/kernel/plugin_host tests kernel/plugin_host,
# tests/ui/cli tests ui/cli, ...); support/ holds the helpers of more than one folder;
# architecture/, bench/ and fuzz/ cut across the tree. CTest labels: unit, integration, gui,
# render, device, slow.
find_package(GTest REQUIRED)
include(GoogleTest)

# signwright_add_test(<name> SOURCES ... [LIBS ...] [LABELS label] [WHOLE])
# WHOLE: the program is one CTest test (for a program that starts something once for all its
# tests, such as a PostgreSQL server).
# One label per suite: gtest_discover_tests passes PROPERTIES on as key-value pairs, so a second
# label would be read as a property name (and `ctest -LE render` would miss the suite).
# One executable per suite; each TEST becomes a CTest test carrying the labels.
# Test programs compile at -O1 in optimised builds: their time is in the code they test (built
# as the preset says), and -O1 compiles a test file in about two thirds of the time -O3 takes.
# Under the sanitizers a program labelled render or slow is not built by default and registers no
# tests: CI's sanitizer run leaves those labels out (.ci/run), so building them only cost time.
function(signwright_add_test name)
  cmake_parse_arguments(ARG "WHOLE" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main GTest::gmock ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    SIGNWRIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SIGNWRIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    SIGNWRIGHT_EXECUTABLE="$<TARGET_FILE:signwright>"
    SIGNWRIGHT_TEST_READERS_DIR="${SIGNWRIGHT_TEST_READERS_DIR}"
    SIGNWRIGHT_NODE="${SIGNWRIGHT_NODE_EXECUTABLE}")
  signwright_warnings(${name})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(SIGNWRIGHT_SANITIZE AND ARG_LABELS MATCHES "^(.*;)?(render|slow)(;.*)?$")
    set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
    return()
  endif()
  list(LENGTH ARG_LABELS label_count)
  if(label_count GREATER 1 OR ARG_WHOLE)
    # gtest_discover_tests hands its properties on word by word, so a second label would arrive as
    # a property of its own: a program with several labels (gui slow) is one test.
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# signwright_use_default_lexicon(<target>): the target reads the default lexicon the build compiles
# from lexicon/data (SIGNWRIGHT_DEFAULT_LEXICON_FILE) and is built after it.
function(signwright_use_default_lexicon target)
  target_compile_definitions(${target} PRIVATE
    SIGNWRIGHT_DEFAULT_LEXICON_FILE="${SIGNWRIGHT_DEFAULT_LEXICON_FILE}")
  if(TARGET signwright_default_lexicon)
    add_dependencies(${target} signwright_default_lexicon)
  endif()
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

# Readers Signwright did not write, for reading exported files back (support/readers: the Khronos
# glTF validator, Apache-2.0; the pose-format reader, MIT; three.js and @pixiv/three-vrm, both
# MIT, for VRM files), pinned by package-lock.json and
# installed with `npm ci` into the build tree. Tests that use them get
# SIGNWRIGHT_TEST_READERS_DIR (the node_modules folder) and SIGNWRIGHT_NODE (the node command);
# without npm they are skipped with the reason.
set(SIGNWRIGHT_TEST_READERS_DIR "" CACHE INTERNAL "node_modules of the test readers")
if(SIGNWRIGHT_NPM_EXECUTABLE AND SIGNWRIGHT_NODE_EXECUTABLE)
  set(readers_dir ${PROJECT_BINARY_DIR}/npm/readers)
  set(readers_stamp ${readers_dir}/node_modules/.signwright-installed)
  add_custom_command(OUTPUT ${readers_stamp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${readers_dir}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/support/readers/package.json
            ${CMAKE_CURRENT_SOURCE_DIR}/support/readers/package-lock.json ${readers_dir}/
    COMMAND ${SIGNWRIGHT_NPM_EXECUTABLE} ci --prefix ${readers_dir} --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${readers_stamp}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/readers/package.json
            ${CMAKE_CURRENT_SOURCE_DIR}/support/readers/package-lock.json
    COMMENT "npm ci: the test readers (gltf-validator, pose-format, three, @pixiv/three-vrm)"
    VERBATIM)
  add_custom_target(signwright_test_readers ALL DEPENDS ${readers_stamp})
  set(SIGNWRIGHT_TEST_READERS_DIR ${readers_dir}/node_modules CACHE INTERNAL "node_modules of the test readers")
endif()

signwright_add_test_folders("")

if(SIGNWRIGHT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
