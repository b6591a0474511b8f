# Recordings of tablets (docs/trace_formats.md): hid-recorder and usbhid-dump traces, evemu and
# evdev-dump recordings and libinput's `record` YAML (through evdev's translation; libevdev for
# the event names, yaml-cpp for the YAML), and the source that plays them.
inkshape_host_folder(recordings
  SOURCES src/hid_recording.cpp src/usbhid_dump.cpp src/evdev_recording.cpp src/libinput_record.cpp
    src/trace_format.cpp src/trace_pen_source.cpp
  PUBLIC inkshape::host_pen inkshape::host_evdev
  PRIVATE PkgConfig::LIBEVDEV yaml-cpp)
