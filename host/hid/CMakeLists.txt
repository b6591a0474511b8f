# The HID report language: report descriptors, the pen layout read from them, decoded reports, and
# UC-Logic vendor parameters. No device access and no other host folder.
inkshape_host_folder(hid
  SOURCES src/report_descriptor.cpp src/pen_layout.cpp src/report_decoder.cpp src/uclogic_params.cpp
  PUBLIC inkshape::util)
