# The tablet through the kernel's evdev node: libevdev (only evdev_node.cpp includes it), the pen
# state machine, and the translation of evdev events into the reports of a standard digitizer.
inkshape_host_folder(evdev
  SOURCES src/evdev_device.cpp src/evdev_pen_state.cpp src/evdev_reports.cpp src/evdev_nodes.cpp src/evdev_node.cpp
          src/evdev_pen_source.cpp
  PUBLIC inkshape::host_pen
  PRIVATE PkgConfig::LIBEVDEV)
