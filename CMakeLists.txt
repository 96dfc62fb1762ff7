cmake_minimum_required(VERSION 3.25)
project(Signwright VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "A word processor for sign languages")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
# Plugins land here in the build tree; the host searches it next to the executable.
set(SIGNWRIGHT_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/bin/plugins)

option(SIGNWRIGHT_BUILD_TESTS "Build the test suites" ON)
option(SIGNWRIGHT_BUILD_BENCHMARKS "Build the benchmarks in tests/bench" ON)
option(SIGNWRIGHT_BUILD_EDITOR "Build the Qt editor (ui/editor) and its tests" ON)
option(SIGNWRIGHT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)
include(cmake/SignwrightWarnings.cmake)

if(SIGNWRIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# Modules, in dependency order: ui -> plugins/devices -> lexicon -> kernel.
foreach(module kernel lexicon plugins devices ui)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

if(SIGNWRIGHT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Every target's links follow the dependency graph of docs/architecture.md.
include(cmake/SignwrightLayers.cmake)
signwright_check_layers()
