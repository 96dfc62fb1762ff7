file(GLOB kernel_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
signwright_add_test(kernel_tests SOURCES ${kernel_test_sources} LIBS Signwright::kernel LABELS unit)
target_include_directories(kernel_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

# The plugin host (kernel/plugin_host), with its zoo of tiny plugins.
add_subdirectory(plugin_host)
