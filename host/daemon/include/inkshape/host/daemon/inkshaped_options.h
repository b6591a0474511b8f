#pragma once

#include <cstdint>
#include <string>

#include "inkshape/host/daemon/daemon.h"

namespace inkshape::host {

/// What inkshaped runs with (README "inkshaped"): the daemon's options, where its pens come from,
/// and how it logs. Filled from a kiosk config (kiosk_config.h), then from the command line.
struct InkshapedOptions : DaemonOptions {
  std::string replay;
  double speed = 1.0;
  std::string config;
  std::string log_level = "info";
  std::string device;
  bool evdev = false;                // --evdev: read tablets through their evdev nodes only
  std::string evdev_path;            // --evdev PATH: that node only
  std::string serial;                // --serial PATH: a tablet on a serial link (docs/serial_link.md)
  std::uint16_t serial_rate_hz = 0;  // --serial-rate: its report rate (0: the tablet's own)
  bool grab = true;                  // evdev nodes are grabbed while read (--no-grab, kiosk grab = no)
};

}  // namespace inkshape::host
