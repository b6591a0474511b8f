#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "inkshape/host/recordings/evdev_recording.h"
#include "inkshape/host/recordings/recording.h"

#include "text_lines.h"

namespace inkshape::host {
namespace {

Error line_error(std::size_t line, const std::string& what) {
  return make_error("line " + std::to_string(line) + ": " + what);
}

struct BlockHeader {
  int interface = 0;
  bool descriptor = false;
  std::int64_t time_us = 0;
};

// "BUS:DEV:IFACE:STREAM   sec.usec" or the older "IFACE:STREAM   sec.usec".
bool parse_header(std::string_view line, BlockHeader& h) {
  const std::size_t space = line.find_first_of(" \t");
  const std::string_view head = line.substr(0, space);
  const bool stream = head.ends_with(":STREAM");
  const bool descr = head.ends_with(":DESCRIPTOR");
  if (!stream && !descr) return false;
  h.descriptor = descr;
  const std::string_view nums = head.substr(0, head.rfind(':'));
  const std::size_t colon = nums.rfind(':');
  const std::string_view iface = colon == std::string_view::npos ? nums : nums.substr(colon + 1);
  std::size_t v = 0;
  if (!text::parse_decimal(iface, v)) return false;
  h.interface = static_cast<int>(v);
  if (space == std::string_view::npos) return false;
  const std::string_view t = text::trim(line.substr(space));
  const std::size_t dot = t.find('.');
  std::size_t sec = 0, usec = 0;
  const std::string_view whole = t.substr(0, dot);
  // Some versions print epoch seconds (10 digits); more than 12 digits is not a timestamp and
  // would overflow microseconds.
  if (whole.empty() || whole.size() > 12) return false;
  for (char c : whole) {
    if (c < '0' || c > '9') return false;
    sec = sec * 10 + static_cast<std::size_t>(c - '0');
  }
  // Fractions finer than a microsecond are dropped.
  const std::string_view frac = dot == std::string_view::npos ? std::string_view{} : t.substr(dot + 1, 6);
  if (!frac.empty() && !text::parse_decimal(frac, usec)) return false;
  for (std::size_t k = frac.size(); k < 6; ++k) usec *= 10;
  h.time_us = static_cast<std::int64_t>(sec) * 1000000 + static_cast<std::int64_t>(usec);
  return true;
}

// One line of a block's bytes, "a1 b2 ...", onto `bytes` (a block holds at most 64 KiB).
Expected<void> append_hex_bytes(std::string_view line, std::size_t ln, std::vector<std::uint8_t>& bytes) {
  std::string_view rest = line;
  while (!rest.empty()) {
    const std::size_t sp = rest.find(' ');
    const std::string_view tok = rest.substr(0, sp);
    if (tok.size() != 2 || text::hex_digit(tok[0]) < 0 || text::hex_digit(tok[1]) < 0)
      return line_error(ln, "\"" + std::string(tok) + "\" is not a hex byte");
    bytes.push_back(static_cast<std::uint8_t>(text::hex_digit(tok[0]) << 4 | text::hex_digit(tok[1])));
    if (bytes.size() > 65536) return line_error(ln, "usbhid-dump block is too large");
    rest = sp == std::string_view::npos ? std::string_view{} : text::trim(rest.substr(sp));
  }
  return Ok{};
}

}  // namespace

Expected<Recording> parse_usbhid_dump(std::string_view text) {
  Recording rec;
  std::map<int, std::size_t> device_of;  // interface -> device index
  auto device = [&](int iface) {
    auto it = device_of.find(iface);
    if (it != device_of.end()) return it->second;
    RecordedDevice d;
    d.interface = iface;
    d.name = "usbhid-dump interface " + std::to_string(iface);
    rec.devices.push_back(d);
    return device_of[iface] = rec.devices.size() - 1;
  };
  text::Lines lines(text);
  std::string_view raw;
  bool in_block = false;
  BlockHeader h;
  std::vector<std::uint8_t> bytes;
  std::size_t block_line = 0;
  bool have_first = false;
  std::int64_t first_us = 0;
  auto flush = [&]() -> Expected<void> {
    if (!in_block) return Ok{};
    in_block = false;
    if (bytes.empty()) return line_error(block_line, "usbhid-dump block has no bytes");
    const std::size_t d = device(h.interface);
    if (h.descriptor) {
      rec.devices[d].descriptor = bytes;
    } else {
      if (!have_first) {
        first_us = h.time_us;
        have_first = true;
      }
      rec.events.push_back({d, h.time_us - first_us, bytes, block_line});
    }
    bytes.clear();
    return Ok{};
  };
  while (lines.next(raw)) {
    const std::size_t ln = lines.number();
    const std::string_view line = text::trim(raw);
    if (line.empty()) {
      if (auto s = flush(); !s) return s.error();
      continue;
    }
    if (line.front() == '#') continue;
    if (!raw.empty() && (raw.front() == ' ' || raw.front() == '\t')) {
      if (!in_block) return line_error(ln, "hex bytes outside a usbhid-dump block");
      if (auto r = append_hex_bytes(line, ln, bytes); !r) return r.error();
      continue;
    }
    if (auto s = flush(); !s) return s.error();
    if (!parse_header(line, h))
      return line_error(ln, "not a usbhid-dump block header (IFACE:STREAM or IFACE:DESCRIPTOR)");
    in_block = true;
    block_line = ln;
  }
  if (auto s = flush(); !s) return s.error();
  if (rec.devices.empty()) return make_error("usbhid-dump capture has no blocks");
  return rec;
}

}  // namespace inkshape::host
