# The tablet whose firmware speaks inkshape's serial link (docs/serial_link.md).
inkshape_host_folder(serial
  SOURCES src/serial_port.cpp src/serial_pen_source.cpp src/tty_identity.cpp
  PUBLIC inkshape::host_pen inkshape::device_proto)
