# The tablet through hidraw: hidapi (only hid_pen_source.cpp includes hidapi.h), and libusb control
# transfers for the UC-Logic vendor initialization.
inkshape_host_folder(hidapi
  SOURCES src/hid_pen_source.cpp src/usb_control.cpp src/uclogic_init.cpp
  PUBLIC inkshape::host_pen
  PRIVATE PkgConfig::HIDAPI PkgConfig::LIBUSB)
