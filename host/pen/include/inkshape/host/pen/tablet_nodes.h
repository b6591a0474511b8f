#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "inkshape/host/pen/multi_pen_source.h"

namespace inkshape::host {

/// A node that enumeration found for a tablet: a hidraw pen node or an evdev pen node.
struct TabletNode {
  std::string path;
  std::string name;
  std::uint16_t vendor_id = 0, product_id = 0;
  int interface = -1;     // hidraw: the USB interface
  bool decodable = true;  // hidraw: its reports carry a pen the host decodes (descriptor or quirk)
};

/// Which nodes to read when none is named: every hidraw pen whose reports decode, and the evdev
/// pen node of each tablet (one VID:PID) that has no such hidraw node: a vendor protocol only the
/// kernel decodes (most Wacoms) or a descriptor without a usable pen. An undecodable hidraw node
/// with no evdev node to stand in is still read, so that the daemon says why it decodes nothing.
/// Keys name a node across replugs: "hidraw:VVVV:PPPP:IF" and "evdev:VVVV:PPPP:NAME".
std::vector<PenBackend::Found> choose_tablet_nodes(const std::vector<TabletNode>& hidraw,
                                                   const std::vector<TabletNode>& evdev);

/// Whether a path names an evdev node (/dev/input/eventN) rather than a hidraw one.
bool is_evdev_path(const std::string& path);

}  // namespace inkshape::host
