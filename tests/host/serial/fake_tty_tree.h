#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "inkshape/host/serial/tty_identity.h"

namespace inkshape::test {

/// A fake /dev and /sys for USB ttys (what the kernel's cdc-acm and udev make), in a temporary
/// folder: `plug` makes /sys/class/tty/NAME lead to a USB device with a serial number and ids,
/// and the by-id link udev would make; `unplug` takes them away. The node itself,
/// `dev/NAME`, is whatever the test puts there (a fake tablet's socket).
class FakeTtyTree {
 public:
  explicit FakeTtyTree(const std::string& name)
      : root_(std::filesystem::temp_directory_path() / ("inkshape-tty-" + std::to_string(::getpid()) + "-" + name)) {
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_ / "dev/serial/by-id");
    std::filesystem::create_directories(root_ / "sys/class/tty");
  }
  ~FakeTtyTree() { std::filesystem::remove_all(root_); }

  host::TtyRoots roots() const { return {(root_ / "dev").string(), (root_ / "sys").string()}; }
  std::string node(const std::string& tty) const { return (root_ / "dev" / tty).string(); }
  std::string by_id(const std::string& serial) const {
    return (root_ / "dev/serial/by-id" / ("usb-inkshape_tablet_" + serial + "-if00")).string();
  }

  /// The USB device `usb_port` (1-2, 1-3...) with `serial` on tty `tty`, its by-id link if asked.
  void plug(const std::string& tty, const std::string& usb_port, const std::string& serial, bool with_by_id = true) {
    namespace fs = std::filesystem;
    const fs::path usb = root_ / "sys/devices/pci0000:00/usb1" / usb_port;
    fs::create_directories(usb / (usb_port + ":1.0/tty") / tty);
    write(usb / "serial", serial);
    write(usb / "idVendor", "1209");
    write(usb / "idProduct", "1e55");
    fs::create_directories(root_ / "sys/class/tty" / tty);
    fs::create_directory_symlink(usb / (usb_port + ":1.0"), root_ / "sys/class/tty" / tty / "device");
    if (with_by_id) fs::create_symlink("../../" + tty, by_id(serial));
  }
  void unplug(const std::string& tty, const std::string& serial) {
    std::filesystem::remove_all(root_ / "sys/class/tty" / tty);
    std::filesystem::remove(by_id(serial));
  }

 private:
  static void write(const std::filesystem::path& file, const std::string& text) { std::ofstream(file) << text << "\n"; }
  std::filesystem::path root_;
};

}  // namespace inkshape::test
