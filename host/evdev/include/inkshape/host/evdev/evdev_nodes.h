#pragma once

#include <string>
#include <vector>

#include "inkshape/host/evdev/evdev_device.h"

namespace inkshape::host {

/// Where evdev nodes are looked for (tests point these at a tree of their own).
struct EvdevScanOptions {
  std::string sysfs_input = "/sys/class/input";  // eventN/device/{name,id/,capabilities/,properties}
  std::string dev_input = "/dev/input";          // eventN
};

/// Lists the evdev nodes that are pen tablets (EvdevDevice::is_pen_tablet), by path, from what
/// sysfs says of them: every user may read sysfs, so a tablet whose node this user may not open
/// is still found, and its access problem can be reported (device_access.h). The devices carry
/// identity, keys and which axes exist, not their ranges (those come when the node is opened).
std::vector<EvdevDevice> enumerate_evdev_pens(const EvdevScanOptions& options = {});

/// The set bits of a sysfs capability bitmask ("1c03 0 0 0": hex words, the most significant
/// first), lowest first. The kernel prints one unsigned long per word, so a word has the kernel's
/// `long` size: this machine's by default (a 32-bit kernel's words hold 32 bits).
std::vector<unsigned> sysfs_bitmask_bits(const std::string& text, unsigned word_bits = 8 * sizeof(long));

}  // namespace inkshape::host
