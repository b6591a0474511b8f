# The pen path: HID descriptors, generic decoding, quirks, normalization into strokes, and the
# sources of raw reports that need no device library (traces, several tablets at once).
add_library(inkshape_host
  src/report_descriptor.cpp
  src/pen_layout.cpp
  src/report_decoder.cpp
  src/canvas_mapping.cpp
  src/pressure_curve.cpp
  src/normalizer.cpp
  src/stroke_builder.cpp
  src/quirks.cpp
  src/quirk_values.cpp
  src/proximity_tracker.cpp
  src/pen_pipeline.cpp
  src/uclogic_params.cpp
  src/pen_gestures.cpp
  src/multi_pen_source.cpp
  src/hid_recording.cpp
  src/usbhid_dump.cpp
  src/evdev_device.cpp
  src/evdev_pen_state.cpp
  src/evdev_reports.cpp
  src/evdev_recording.cpp
  src/evdev_nodes.cpp
  src/evdev_node.cpp
  src/evdev_pen_source.cpp
  src/tablet_nodes.cpp
  src/trace_pen_source.cpp
  src/serial_port.cpp
  src/serial_pen_source.cpp
  src/device_access.cpp)
add_library(inkshape::host ALIAS inkshape_host)
target_include_directories(inkshape_host PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# libevdev reads evdev nodes (only evdev_node.cpp and, for event names, evdev_recording.cpp include it).
target_link_libraries(inkshape_host PUBLIC inkshape::core_sketch inkshape::util inkshape::device_proto PRIVATE inkshape_warnings
  PkgConfig::LIBEVDEV)
target_compile_definitions(inkshape_host PRIVATE INKSHAPE_QUIRKS_SOURCE_DIR="${INKSHAPE_SOURCE_DATA_DIR}/quirks")

# The device side: hidapi (only hid_pen_source.cpp includes hidapi.h) and libusb control transfers.
add_library(inkshape_host_hid
  src/hid_pen_source.cpp
  src/usb_control.cpp)
add_library(inkshape::host_hid ALIAS inkshape_host_hid)
target_link_libraries(inkshape_host_hid PUBLIC inkshape::host PRIVATE inkshape_warnings PkgConfig::HIDAPI PkgConfig::LIBUSB)

# The daemon's engine: pen path -> modelling session -> viewers on the socket and exports.
add_library(inkshape_daemon
  src/daemon.cpp
  src/contour_overlay.cpp
  src/curve_overlay.cpp
  src/curve_pen.cpp
  src/mesh_server.cpp
  src/scene_frames.cpp
  src/scene_writer.cpp)
add_library(inkshape::daemon ALIAS inkshape_daemon)
target_link_libraries(inkshape_daemon PUBLIC inkshape::host inkshape::protocol inkshape::core_scene
  PRIVATE inkshape::core inkshape_warnings)

add_executable(inkshaped src/inkshaped.cpp)
target_link_libraries(inkshaped PRIVATE inkshape::daemon inkshape::host_hid CLI11::CLI11 inkshape_warnings)
install(TARGETS inkshaped RUNTIME DESTINATION bin)

# Running without root: the udev rule that opens pen tablets to the logged-in user, and the
# daemon as a systemd user service (README, "Using a real tablet").
include(GNUInstallDirs)
set(INKSHAPE_UDEV_RULES ${INKSHAPE_SOURCE_DATA_DIR}/udev/70-inkshape-tablets.rules)
install(FILES ${INKSHAPE_UDEV_RULES} DESTINATION lib/udev/rules.d)
# The unit names the installed daemon: made at install time, so `cmake --install --prefix P` (and
# DESTDIR) point it at P/bin/inkshaped.
install(CODE "
  set(INKSHAPE_BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  set(INKSHAPE_DOCDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}\")
  configure_file(\"${INKSHAPE_SOURCE_DATA_DIR}/systemd/inkshaped.service.in\"
                 \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/systemd/user/inkshaped.service\" @ONLY)
  message(STATUS \"Installing: \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/systemd/user/inkshaped.service\")")
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
target_compile_definitions(inkshape_host PRIVATE
  INKSHAPE_UDEV_RULES_SOURCE="${INKSHAPE_UDEV_RULES}"
  INKSHAPE_UDEV_RULES_INSTALLED="${CMAKE_INSTALL_PREFIX}/lib/udev/rules.d/70-inkshape-tablets.rules")
