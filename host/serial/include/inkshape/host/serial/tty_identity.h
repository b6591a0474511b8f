#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace inkshape::host {

/// Where the device nodes and sysfs are: the real ones by default, a fake tree in tests.
struct TtyRoots {
  std::string dev = "/dev";
  std::string sys = "/sys";
};

/// What names a USB serial tablet across replugs (docs/serial_link.md §1): the tty's
/// `/dev/serial/by-id` link, and the USB device's serial number and ids from sysfs. A replugged
/// tablet may come back as another ttyACM; these stay.
struct TtyIdentity {
  std::string by_id;       // /dev/serial/by-id/usb-..., empty when udev made none
  std::string usb_serial;  // the USB device's `serial` attribute, empty when it has none
  std::uint16_t vendor_id = 0, product_id = 0;

  /// Whether both name one tablet: the same serial number (a device without one is never known
  /// again) and the same ids.
  bool same_device(const TtyIdentity& other) const {
    return !usb_serial.empty() && usb_serial == other.usb_serial && vendor_id == other.vendor_id &&
           product_id == other.product_id;
  }

  friend bool operator==(const TtyIdentity&, const TtyIdentity&) = default;
};

/// The identity of the tty at `path` (a node, or a link to one such as a by-id name), or none
/// when it is no USB tty (a pty, a socket, a built-in UART).
std::optional<TtyIdentity> tty_identity(const std::string& path, const TtyRoots& roots = {});

/// Where the tablet of `identity` is now: its by-id link when it still leads to a node, else the
/// tty whose USB device has the same serial number and ids; none while it is unplugged.
std::optional<std::string> find_tty(const TtyIdentity& identity, const TtyRoots& roots = {});

}  // namespace inkshape::host
