#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "inkshape/host/evdev/evdev_device.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

/// One open evdev node: the seam between EvdevPenSource and libevdev, so that the source's
/// logic (frames, loss, replug) is tested with nodes made of data.
class EvdevNode {
 public:
  enum class Status { events, timeout, gone };
  virtual ~EvdevNode() = default;
  /// The node's identity, keys and axis ranges as opened.
  virtual const EvdevDevice& device() const = 0;
  /// Waits up to `timeout_ms` (negative: forever) and appends the events that arrived, with
  /// CLOCK_MONOTONIC times. After the kernel dropped events (SYN_DROPPED) the events appended are
  /// the ones that bring the state up to date, ending in a SYN_REPORT (libevdev's resync), so
  /// the reader never sees the drop. `gone` once the device is unplugged.
  virtual Status read(int timeout_ms, std::vector<EvdevEvent>& out) = 0;
};

/// How nodes are opened: open_evdev_node for real ones, fakes in tests. `grab`: the node's events
/// are inkshape's alone while it reads them.
using EvdevOpener = std::function<Expected<std::unique_ptr<EvdevNode>>(const std::string& path, bool grab)>;

/// Opens /dev/input/eventN through libevdev, read-only, its events timed on CLOCK_MONOTONIC, and
/// with `grab` grabbed (EVIOCGRAB: the desktop's cursor does not move or click while the user
/// draws; the grab goes with the node). Errors: the node's access problem and its fix
/// (device_access.h), a file that is not an evdev node, a node that is not a pen tablet, a clock
/// that cannot be set, a node another program has grabbed.
Expected<std::unique_ptr<EvdevNode>> open_evdev_node(const std::string& path, bool grab = true);

}  // namespace inkshape::host
