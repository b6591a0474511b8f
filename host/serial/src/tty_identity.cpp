#include "inkshape/host/serial/tty_identity.h"

#include <filesystem>
#include <fstream>

namespace inkshape::host {
namespace {

namespace fs = std::filesystem;

fs::path resolved(const fs::path& p) {
  std::error_code ec;
  const fs::path r = fs::canonical(p, ec);
  return ec ? fs::path() : r;
}

std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

std::uint16_t hex16(const std::string& s) {
  try {
    const unsigned long v = std::stoul(s, nullptr, 16);
    return v <= 0xffff ? static_cast<std::uint16_t>(v) : 0;
  } catch (const std::exception&) {
    return 0;
  }
}

/// The USB device above a tty's sysfs `device` (the interface for ttyACM, the usb-serial port
/// below it for ttyUSB): the first ancestor with `idVendor`.
std::optional<TtyIdentity> usb_device_of(const fs::path& tty_class_dir) {
  fs::path dir = resolved(tty_class_dir / "device");
  for (int up = 0; up < 4 && !dir.empty() && dir.has_relative_path(); ++up, dir = dir.parent_path()) {
    std::error_code ec;
    if (!fs::exists(dir / "idVendor", ec)) continue;
    TtyIdentity id;
    id.usb_serial = first_line(dir / "serial");
    id.vendor_id = hex16(first_line(dir / "idVendor"));
    id.product_id = hex16(first_line(dir / "idProduct"));
    return id;
  }
  return std::nullopt;
}

/// The by-id link that leads to `node`, if udev made one.
std::string by_id_link(const fs::path& node, const TtyRoots& roots) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(roots.dev) / "serial" / "by-id", ec))
    if (resolved(entry.path()) == node) return entry.path().string();
  return {};
}

}  // namespace

std::optional<TtyIdentity> tty_identity(const std::string& path, const TtyRoots& roots) {
  const fs::path node = resolved(path);
  if (node.empty()) return std::nullopt;
  auto id = usb_device_of(fs::path(roots.sys) / "class" / "tty" / node.filename());
  if (!id) return std::nullopt;
  id->by_id = by_id_link(node, roots);
  return id;
}

std::optional<std::string> find_tty(const TtyIdentity& identity, const TtyRoots& roots) {
  if (!identity.by_id.empty() && !resolved(identity.by_id).empty()) return identity.by_id;
  if (identity.usb_serial.empty()) return std::nullopt;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(roots.sys) / "class" / "tty", ec)) {
    const auto id = usb_device_of(entry.path());
    const fs::path node = fs::path(roots.dev) / entry.path().filename();
    if (id && id->same_device(identity) && fs::exists(node, ec)) return node.string();
  }
  return std::nullopt;
}

}  // namespace inkshape::host
