#pragma once

#include <string>

namespace inkshape::host {

/// Whether this process may read and write a device node, and what to do when it may not.
struct DeviceAccess {
  bool ok = false;
  std::string problem;  // when not ok: the node, what is missing, its owner, group and mode
  std::string fix;      // when not ok: the udev rule to install, or the command to run now
};

/// Checks a /dev/hidraw* or /dev/input/event* node for read and write access (access(2), as the
/// process's real user), so that an unopenable tablet gets a message that names the node, the
/// missing permission and the exact fix instead of a bare "permission denied".
DeviceAccess device_access(const std::string& node);

/// The udev rule that opens pen tablets to the logged-in user: the installed one when it exists,
/// else the source tree's (data/udev/70-inkshape-tablets.rules).
std::string udev_rules_path();

}  // namespace inkshape::host
