# Input devices (docs/devices.md): transports (serial through termios, HID through hidapi, USB
# through libusb, simulated), protocol codecs, calibration, One Euro filtering and the capture
# pipeline in the static library signwright_devices; the glove drivers as device plugins in drivers/.
find_package(PkgConfig REQUIRED)
# hidapi is loaded at run time (either backend); only its header is needed to build.
pkg_check_modules(HIDAPI REQUIRED hidapi-hidraw)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)

file(GLOB_RECURSE devices_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(signwright_devices STATIC ${devices_sources})
add_library(Signwright::devices ALIAS signwright_devices)
target_include_directories(signwright_devices
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${HIDAPI_INCLUDE_DIRS})
target_link_libraries(signwright_devices
  PUBLIC Signwright::kernel Threads::Threads
  PRIVATE PkgConfig::LIBUSB ${CMAKE_DL_LIBS} util)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # The library is linked into the driver plugins too, which must stay unloadable.
  target_compile_options(signwright_devices PRIVATE -fno-gnu-unique)
endif()
signwright_warnings(signwright_devices)

# The calibration poses are reviewable data, embedded at build time.
include(${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake)
signwright_embed_text(signwright_devices ${CMAKE_CURRENT_SOURCE_DIR}/data/calibration_poses.json
                      ${CMAKE_CURRENT_BINARY_DIR}/generated/calibration_poses_json.cpp
                      signwright::devices::detail calibrationPosesJsonText)

add_subdirectory(drivers)
