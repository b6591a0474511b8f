# Recordings of tablets (docs/trace_formats.md): hid-recorder and usbhid-dump traces, evemu and
# evdev-dump recordings (through evdev's translation; libevdev for the event names), and the
# source that plays them.
inkshape_host_folder(recordings
  SOURCES src/hid_recording.cpp src/usbhid_dump.cpp src/evdev_recording.cpp src/trace_pen_source.cpp
  PUBLIC inkshape::host_pen inkshape::host_evdev
  PRIVATE PkgConfig::LIBEVDEV)
