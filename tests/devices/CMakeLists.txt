# The device layer's tests (label "device"): codecs, transports and simulators on pseudo-terminals,
# calibration, filtering, the pipeline, and the glove driver plugins loaded from bin/plugins.
set(device_plugins sw_device_opengloves sw_device_5dt sw_device_cyberglove sw_device_hid_glove)

file(GLOB device_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER device_test_sources EXCLUDE REGEX "_command_test\\.cpp$")
signwright_add_test(device_tests SOURCES ${device_test_sources} ${CMAKE_CURRENT_SOURCE_DIR}/device_test_support.cpp
                    LIBS signwright_devices Signwright::plugin_host LABELS device)
target_compile_definitions(device_tests PRIVATE SIGNWRIGHT_PLUGIN_DIR="${SIGNWRIGHT_PLUGIN_OUTPUT_DIR}")
add_dependencies(device_tests ${device_plugins})

# The commands, through the real executable.
file(GLOB device_command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command_test.cpp)
signwright_add_test(device_command_tests
                    SOURCES ${device_command_sources} ${PROJECT_SOURCE_DIR}/tests/support/run_command.cpp
                    LIBS signwright_devices LABELS device)
target_include_directories(device_command_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
if(TARGET signwright_lexicon)
  target_link_libraries(device_command_tests PRIVATE signwright_lexicon)
endif()
add_dependencies(device_command_tests signwright ${device_plugins})
