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

# signwright_add_test_folders([EXCEPT <folder>...]): every direct subfolder of the calling folder
# that has a CMakeLists.txt, so a folder of tests mirroring one of the source tree is found as it is
# added (tests/plugins, tests/ui call it too).
function(signwright_add_test_folders)
  cmake_parse_arguments(ARG "" "" "EXCEPT" ${ARGN})
  file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  foreach(dir ${test_dirs})
    get_filename_component(leaf ${dir} NAME)
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT leaf IN_LIST ARG_EXCEPT)
      add_subdirectory(${leaf})
    endif()
  endforeach()
endfunction()

signwright_add_test_folders(EXCEPT bench)

if(SIGNWRIGHT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
