# The exporters (README.md, docs/export.md): first the library they share (common/: an avatar's
# joints posed, files written whole), then every other folder here, one exporter plugin each.
add_subdirectory(common)
file(GLOB exporter_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${exporter_dirs})
  get_filename_component(exporter ${dir} NAME)
  if(exporter STREQUAL "common" OR NOT IS_DIRECTORY ${dir} OR NOT EXISTS ${dir}/CMakeLists.txt)
    continue()
  endif()
  signwright_plugin_selected(export/${exporter} selected)
  if(selected)
    add_subdirectory(${exporter})
  endif()
endforeach()
