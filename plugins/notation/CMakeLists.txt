# The notation systems (README.md, docs/notation.md): first the bridge between notation and motion
# that they share (a library, not a plugin), then every other folder here, one notation system
# each, made by signwright_add_notation() (cmake/SignwrightNotationPlugin.cmake).
include(${PROJECT_SOURCE_DIR}/cmake/SignwrightNotationPlugin.cmake)

add_subdirectory(bridge)
file(GLOB system_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${system_dirs})
  get_filename_component(system ${dir} NAME)
  if(system STREQUAL "bridge" OR NOT IS_DIRECTORY ${dir} OR NOT EXISTS ${dir}/CMakeLists.txt)
    continue()
  endif()
  signwright_plugin_selected(notation/${system} selected)
  if(selected)
    add_subdirectory(${system})
  endif()
endforeach()
