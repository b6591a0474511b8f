# Opening tablets by the kind of their path, or every one as it is plugged in: the one folder, with
# the daemon, that sees every source (inkshaped and inkshape-replay open tablets through it).
inkshape_host_folder(tablets
  SOURCES src/open_tablet.cpp
  PUBLIC inkshape::host_pen
  PRIVATE inkshape::host_hidapi inkshape::host_evdev inkshape::host_serial)
