# Plugins: one folder per plugin (avatars, renderers, notation systems, exporters/importers), each
# with a CMakeLists.txt that calls signwright_add_plugin() (cmake/SignwrightPlugin.cmake,
# docs/plugins.md), and group folders of plugins that share code (notation/: the notation systems
# and their bridge). They are built into ${SIGNWRIGHT_PLUGIN_OUTPUT_DIR} and installed into
# <prefix>/<libdir>/signwright/plugins. Every folder has a README.md.
include(${PROJECT_SOURCE_DIR}/cmake/SignwrightPlugin.cmake)

set(SIGNWRIGHT_PLUGINS "all" CACHE STRING
    "Plugin folders to build: 'all', 'none', or a list of folder names (renderer_gl;avatar_generated); a group by its name (notation) or one plugin of it as group/folder (notation/stokoe)")

# signwright_plugin_selected(<folder> <variable>): whether SIGNWRIGHT_PLUGINS selects the folder
# (a top-level one, or group/folder): "all", its name, the name of its group, or, for a group,
# the name of one of its folders.
function(signwright_plugin_selected folder variable)
  set(selected OFF)
  if(SIGNWRIGHT_PLUGINS STREQUAL "all")
    set(selected ON)
  elseif(NOT SIGNWRIGHT_PLUGINS STREQUAL "none")
    foreach(name ${SIGNWRIGHT_PLUGINS})
      if(name STREQUAL folder OR folder MATCHES "^${name}/" OR name MATCHES "^${folder}/")
        set(selected ON)
      endif()
    endforeach()
  endif()
  set(${variable} ${selected} PARENT_SCOPE)
endfunction()

file(GLOB plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${plugin_dirs})
  get_filename_component(leaf ${dir} NAME)
  if(NOT IS_DIRECTORY ${dir} OR NOT EXISTS ${dir}/CMakeLists.txt)
    continue()
  endif()
  signwright_plugin_selected(${leaf} selected)
  if(selected)
    add_subdirectory(${leaf})
  endif()
endforeach()
