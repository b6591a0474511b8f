# Freestanding: no heap, no exceptions, no RTTI, no OS calls. The same sources build
# for a Cortex-M with arm-none-eabi-g++ (see tests/firmware_cross_build.cmake).
add_library(inkshape_device_proto STATIC
  src/report_descriptor.cpp
  src/pen_report.cpp
  src/capabilities_report.cpp
  src/firmware.cpp
  src/tablet_app.cpp
  src/pen_script.cpp
  src/serial_frame.cpp
  src/serial_requests.cpp)
add_library(inkshape::device_proto ALIAS inkshape_device_proto)
target_include_directories(inkshape_device_proto PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_options(inkshape_device_proto PRIVATE -fno-exceptions -fno-rtti -ffreestanding)
target_link_libraries(inkshape_device_proto PRIVATE inkshape_warnings)
