#include "inkshape/host/evdev/evdev_nodes.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <linux/input-event-codes.h>
#include <sstream>

namespace inkshape::host {

namespace {

std::string read_line(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string s;
  std::getline(in, s);
  return s;
}

std::uint16_t read_hex16(const std::filesystem::path& p) {
  return static_cast<std::uint16_t>(std::strtoul(read_line(p).c_str(), nullptr, 16));
}

/// The number in "event12", for listing nodes in their order.
int event_number(const std::string& name) { return std::atoi(name.c_str() + 5); }

/// What sysfs says of one eventN directory.
EvdevDevice describe(const std::filesystem::path& event_dir, const EvdevScanOptions& o) {
  const std::filesystem::path dev = event_dir / "device";
  EvdevDevice d;
  d.path = o.dev_input + "/" + event_dir.filename().string();
  d.name = read_line(dev / "name");
  d.bus = read_hex16(dev / "id" / "bustype");
  d.vendor_id = read_hex16(dev / "id" / "vendor");
  d.product_id = read_hex16(dev / "id" / "product");
  for (unsigned k : sysfs_bitmask_bits(read_line(dev / "capabilities" / "key")))
    if (k <= KEY_MAX) d.keys.insert(static_cast<std::uint16_t>(k));
  for (unsigned a : sysfs_bitmask_bits(read_line(dev / "capabilities" / "abs"))) {
    if (a == ABS_X) d.x = EvdevAxis{};
    if (a == ABS_Y) d.y = EvdevAxis{};
    if (a == ABS_PRESSURE) d.pressure = EvdevAxis{};
    if (a == ABS_TILT_X) d.tilt_x = EvdevAxis{};
    if (a == ABS_TILT_Y) d.tilt_y = EvdevAxis{};
  }
  const auto props = sysfs_bitmask_bits(read_line(dev / "properties"));
  d.direct = std::find(props.begin(), props.end(), INPUT_PROP_DIRECT) != props.end();
  return d;
}

}  // namespace

std::vector<unsigned> sysfs_bitmask_bits(const std::string& text, unsigned word_bits) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string w; in >> w;) words.push_back(w);
  std::vector<unsigned> bits;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const unsigned long long v = std::strtoull(words[words.size() - 1 - i].c_str(), nullptr, 16);
    for (unsigned b = 0; b < word_bits && b < 64; ++b)
      if ((v >> b) & 1ull) bits.push_back(static_cast<unsigned>(i * word_bits + b));
  }
  return bits;
}

std::vector<EvdevDevice> enumerate_evdev_pens(const EvdevScanOptions& o) {
  std::vector<std::filesystem::path> dirs;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(o.sysfs_input, ec))
    if (entry.path().filename().string().starts_with("event")) dirs.push_back(entry.path());
  std::sort(dirs.begin(), dirs.end(), [](const auto& a, const auto& b) {
    return event_number(a.filename().string()) < event_number(b.filename().string());
  });
  std::vector<EvdevDevice> pens;
  for (const auto& dir : dirs)
    if (EvdevDevice d = describe(dir, o); d.is_pen_tablet()) pens.push_back(std::move(d));
  return pens;
}

}  // namespace inkshape::host
