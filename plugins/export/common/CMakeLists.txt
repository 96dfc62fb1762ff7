# What the exporters share: a static library linked into each exporter plugin (and its tests).
add_library(signwright_export_common STATIC src/export_common.cpp)
add_library(Signwright::export_common ALIAS signwright_export_common)
target_include_directories(signwright_export_common PUBLIC include)
signwright_plugin_settings(signwright_export_common)
target_link_libraries(signwright_export_common PUBLIC Signwright::kernel)
