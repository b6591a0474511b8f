#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "inkshape/host/pen/pen_source.h"
#include "inkshape/host/pen/quirks.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

struct TabletOpenOptions {
  std::vector<Quirk> quirks;                    // hidraw: UC-Logic initialization, and which reports decode
  std::uint16_t vendor_id = 0, product_id = 0;  // hidraw without a path: the first pen of this VID:PID
  bool serial = false;                          // the path is a serial link's (docs/serial_link.md)
  std::uint16_t serial_rate_hz = 0;             // with serial: the report rate to set (0: the tablet's own)
  bool grab = true;                             // evdev: the node's events are inkshape's alone while read
  std::function<void(const std::string&)> warn;  // what opening warns of (a UC-Logic initialization that failed)
};

/// One tablet, by the kind of its path: a serial link's tablet (options.serial), an evdev node
/// (/dev/input/eventN), or a hidraw node (or, with no path, the first pen tablet, of the VID:PID
/// if given). What inkshaped's --device/--evdev/--serial and inkshape-replay record open.
Expected<std::unique_ptr<PenSource>> open_tablet(const std::string& path, const TabletOpenOptions& options);

/// Every pen tablet now and as it is plugged in: through hidraw where its reports decode (its
/// descriptor or a quirk), through evdev for the others; `evdev_only`: through evdev always.
std::unique_ptr<PenSource> open_every_tablet(const TabletOpenOptions& options, bool evdev_only);

}  // namespace inkshape::host
