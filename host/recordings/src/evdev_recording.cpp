#include "inkshape/host/recordings/evdev_recording.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <libevdev/libevdev.h>
#include <map>
#include <sstream>

#include "inkshape/host/evdev/evdev_pen_state.h"
#include "inkshape/host/evdev/evdev_reports.h"

#include "text_lines.h"

namespace inkshape::host {

namespace {

Error line_error(std::size_t line, const std::string& what) {
  return make_error("line " + std::to_string(line) + ": " + what);
}

/// Times past this many seconds (about 31,700 years) are no recording's: their microseconds would
/// overflow.
constexpr long long kMaxSeconds = 1'000'000'000'000;

/// `sec.usec` as two integers (docs/trace_formats.md §1: never as one float).
bool parse_time(const std::string& s, std::int64_t& us) {
  const std::size_t dot = s.find('.');
  if (dot == std::string::npos || dot == 0 || s.size() - dot - 1 != 6) return false;
  char* end = nullptr;
  const long long sec = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + dot || sec < 0 || sec > kMaxSeconds) return false;
  const long long usec = std::strtoll(s.c_str() + dot + 1, &end, 10);
  if (end != s.c_str() + s.size() || usec < 0) return false;
  us = sec * 1'000'000 + usec;
  return true;
}

bool parse_number(const std::string& s, int base, long long& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtoll(s.c_str(), &end, base);
  return end == s.c_str() + s.size();
}

/// What evemu's header says, from its tagged lines or, failing those, from its `#` description.
struct EvemuHeader {
  std::map<unsigned, EvdevAxis> abs, abs_described;
  std::set<std::uint16_t> keys, keys_described;
  int described_type = -1, described_code = -1;
};

/// evemu's description lines: "#   Event type 1 (EV_KEY)", "#     Event code 320 (...)",
/// "#       Min      200".
void read_description(std::string_view comment, EvemuHeader& h, EvdevDevice& d) {
  std::istringstream in{std::string(comment)};
  std::string a, b;
  long long n = 0;
  in >> a;
  if (a == "Input") {
    std::string rest;
    std::getline(in, rest);
    if (rest.starts_with(" device name: ")) {
      d.name = rest.substr(14);
      if (d.name.size() >= 2 && d.name.front() == '"' && d.name.back() == '"')
        d.name = d.name.substr(1, d.name.size() - 2);
    } else if (rest.starts_with(" device ID: ")) {
      unsigned bus = 0, vid = 0, pid = 0;
      if (std::sscanf(rest.c_str(), " device ID: bus %x vendor %x product %x", &bus, &vid, &pid) == 3) {
        d.bus = static_cast<std::uint16_t>(bus);
        d.vendor_id = static_cast<std::uint16_t>(vid);
        d.product_id = static_cast<std::uint16_t>(pid);
      }
    }
    return;
  }
  if (a == "Event" && (in >> b) && (in >> n)) {
    if (b == "type") h.described_type = static_cast<int>(n), h.described_code = -1;
    if (b == "code") h.described_code = static_cast<int>(n);
    if (b == "code" && h.described_type == EV_KEY) h.keys_described.insert(static_cast<std::uint16_t>(n));
    return;
  }
  if (h.described_type != EV_ABS || h.described_code < 0 || !(in >> n)) return;
  EvdevAxis& axis = h.abs_described[static_cast<unsigned>(h.described_code)];
  if (a == "Value") axis.value = static_cast<std::int32_t>(n);
  if (a == "Min") axis.minimum = static_cast<std::int32_t>(n);
  if (a == "Max") axis.maximum = static_cast<std::int32_t>(n);
  if (a == "Resolution") axis.resolution = static_cast<std::int32_t>(n);
}

/// `B: <type> <bytes>`: a bitmask continued over lines of the same type.
void read_bits(std::istringstream& in, EvemuHeader& h, std::map<unsigned, std::size_t>& offsets) {
  std::string tok;
  if (!(in >> tok)) return;
  const unsigned type = static_cast<unsigned>(std::strtoul(tok.c_str(), nullptr, 16));
  std::size_t& byte = offsets[type];
  while (in >> tok) {
    const unsigned bits = static_cast<unsigned>(std::strtoul(tok.c_str(), nullptr, 16));
    for (unsigned i = 0; i < 8; ++i)
      if (type == EV_KEY && (bits >> i) & 1u) h.keys.insert(static_cast<std::uint16_t>(byte * 8 + i));
    ++byte;
  }
}

/// `E: <sec>.<usec> <type> <code> <value>`.
Expected<EvdevEvent> read_evemu_event(std::istringstream& in, std::size_t line) {
  std::string t, type, code, value;
  if (!(in >> t >> type >> code >> value)) return line_error(line, "an evemu event needs a time, type, code and value");
  EvdevEvent e;
  long long ty = 0, co = 0, v = 0;
  if (!parse_time(t, e.time_us)) return line_error(line, "bad time \"" + t + "\" (expected seconds.microseconds)");
  if (!parse_number(type, 16, ty) || !parse_number(code, 16, co) || !parse_number(value, 10, v) || ty < 0 ||
      ty > 0x1f || co < 0 || co > 0x2ff)
    return line_error(line, "bad evemu event (type and code in hex, value in decimal)");
  e.type = static_cast<std::uint16_t>(ty);
  e.code = static_cast<std::uint16_t>(co);
  e.value = static_cast<std::int32_t>(v);
  e.line = line;
  return e;
}

}  // namespace

void EvdevRecording::add_keys_used() {
  for (const EvdevEvent& e : events)
    if (e.type == EV_KEY) device.keys.insert(e.code);
}

Expected<EvdevRecording> parse_evemu(std::string_view text) {
  EvdevRecording r;
  EvemuHeader h;
  std::map<unsigned, std::size_t> bit_offsets;
  text::Lines lines(text);
  std::string_view raw;
  while (lines.next(raw)) {
    std::string_view line = text::trim(raw);
    if (line.empty()) continue;
    if (line.front() == '#') {
      read_description(text::trim(line.substr(1)), h, r.device);
      continue;
    }
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    if (line.size() < 2 || line[1] != ':') return line_error(lines.number(), "not an evemu line");
    std::istringstream in{std::string(line.substr(2))};
    switch (line[0]) {
      case 'N': r.device.name = std::string(text::trim(line.substr(2))); break;
      case 'I': {
        unsigned bus = 0, vid = 0, pid = 0;
        if (!(in >> std::hex >> bus >> vid >> pid)) return line_error(lines.number(), "I: needs bus, vendor, product");
        r.device.bus = static_cast<std::uint16_t>(bus);
        r.device.vendor_id = static_cast<std::uint16_t>(vid);
        r.device.product_id = static_cast<std::uint16_t>(pid);
        break;
      }
      case 'P': {
        unsigned first = 0;
        if ((in >> std::hex >> first) && (first & (1u << INPUT_PROP_DIRECT))) r.device.direct = true;
        break;
      }
      case 'B': read_bits(in, h, bit_offsets); break;
      case 'A': {
        unsigned code = 0;
        EvdevAxis a;
        int fuzz = 0, flat = 0;
        if (!(in >> std::hex >> code >> std::dec >> a.minimum >> a.maximum >> fuzz >> flat))
          return line_error(lines.number(), "A: needs code, min, max, fuzz, flat[, resolution]");
        in >> a.resolution;
        h.abs[code] = a;
        break;
      }
      case 'E': {
        auto e = read_evemu_event(in, lines.number());
        if (!e) return e.error();
        r.events.push_back(*e);
        break;
      }
      default: break;  // later evemu versions' tags
    }
  }
  r.device.keys = h.keys.empty() ? h.keys_described : h.keys;
  if (r.device.name.empty()) r.device.name = "evemu recording";
  for (const auto& [code, axis] : h.abs.empty() ? h.abs_described : h.abs)
    if (auto* slot = r.device.pen_axis(code)) *slot = axis;
  r.add_keys_used();
  return r;
}

Expected<EvdevRecording> parse_evdev_dump(std::string_view text) {
  EvdevRecording r;
  text::Lines lines(text);
  std::string_view raw;
  std::optional<std::int64_t> first;
  bool clock_went_back = false;
  while (lines.next(raw)) {
    const std::string_view line = text::trim(raw);
    if (line.empty() || line.front() == '#') continue;
    std::istringstream in{std::string(line)};
    std::string node, t, type, code, value;
    if (!(in >> node >> t >> type >> code >> value))
      return line_error(lines.number(), "an evdev-dump line needs node, time, type, code and value");
    EvdevEvent e;
    long long v = 0;
    if (!parse_time(t, e.time_us)) return line_error(lines.number(), "bad time \"" + t + "\"");
    const int ty = libevdev_event_type_from_name(type.c_str());
    const int co = ty < 0 ? -1 : libevdev_event_code_from_name(static_cast<unsigned>(ty), code.c_str());
    if (ty < 0 || co < 0) return line_error(lines.number(), "unknown event " + type + " " + code);
    if (!value.starts_with("0x") || !parse_number(value.substr(2), 16, v) || v > 0xFFFFFFFFll)
      return line_error(lines.number(), "bad value \"" + value + "\" (expected 0x and 32-bit hex)");
    if (!first) first = e.time_us, r.device.path = node, r.device.name = "evdev-dump of " + node;
    e.time_us -= *first;
    if (!r.events.empty() && e.time_us < r.events.back().time_us) {  // the wall clock was set back
      if (!clock_went_back)
        r.notes.push_back("line " + std::to_string(lines.number()) + ": the clock went back " +
                          std::to_string(r.events.back().time_us - e.time_us) +
                          " us; such events keep the time of the one before them");
      clock_went_back = true;
      e.time_us = r.events.back().time_us;
    }
    e.type = static_cast<std::uint16_t>(ty);
    e.code = static_cast<std::uint16_t>(co);
    e.value = static_cast<std::int32_t>(static_cast<std::uint32_t>(v));
    e.line = lines.number();
    r.events.push_back(e);
  }
  if (r.events.empty()) return make_error("evdev-dump has no events");
  r.add_keys_used();
  return r;
}

std::string write_evemu(const EvdevRecording& r) {
  const EvdevDevice& d = r.device;
  std::string out = "# EVEMU 1.3\n# Input device name: \"" + d.name + "\"\nN: " + d.name + "\n";
  char buf[160];
  std::snprintf(buf, sizeof buf, "I: %04x %04x %04x 0000\nP: %02x 00 00 00 00 00 00 00\n", d.bus, d.vendor_id,
                d.product_id, d.direct ? 1u << INPUT_PROP_DIRECT : 0u);
  out += buf;
  std::vector<std::uint8_t> key_bits(KEY_MAX / 8 + 1, 0);
  for (std::uint16_t k : d.keys)
    if (k <= KEY_MAX) key_bits[k / 8] = static_cast<std::uint8_t>(key_bits[k / 8] | (1u << (k % 8)));
  for (std::size_t i = 0; i < key_bits.size(); i += 8) {
    out += "B: 01";
    for (std::size_t j = i; j < i + 8 && j < key_bits.size(); ++j) {
      std::snprintf(buf, sizeof buf, " %02x", key_bits[j]);
      out += buf;
    }
    out += "\n";
  }
  const std::pair<unsigned, const std::optional<EvdevAxis>*> axes[] = {
      {ABS_X, &d.x}, {ABS_Y, &d.y}, {ABS_PRESSURE, &d.pressure}, {ABS_TILT_X, &d.tilt_x}, {ABS_TILT_Y, &d.tilt_y}};
  for (const auto& [code, axis] : axes)
    if (*axis) {
      std::snprintf(buf, sizeof buf, "A: %02x %d %d 0 0 %d\n", code, (*axis)->minimum, (*axis)->maximum,
                    (*axis)->resolution);
      out += buf;
    }
  for (const EvdevEvent& e : r.events) {
    const char* type = libevdev_event_type_get_name(e.type);
    const char* code = libevdev_event_code_get_name(e.type, e.code);
    std::snprintf(buf, sizeof buf, "E: %lld.%06lld %04x %04x %d\t# %s / %s %d\n",
                  static_cast<long long>(e.time_us / 1'000'000), static_cast<long long>(e.time_us % 1'000'000), e.type,
                  e.code, e.value, type ? type : "?", code ? code : "?", e.value);
    out += buf;
  }
  return out;
}

void guess_missing_axes(EvdevRecording& r) {
  std::map<unsigned, std::pair<std::int32_t, std::int32_t>> seen;
  for (const EvdevEvent& e : r.events) {
    if (e.type != EV_ABS) continue;
    auto [it, fresh] = seen.try_emplace(e.code, e.value, e.value);
    it->second.first = std::min(it->second.first, e.value);
    it->second.second = std::max(it->second.second, e.value);
  }
  for (const auto& [code, span] : seen) {
    std::optional<EvdevAxis>* slot = r.device.pen_axis(code);
    if (!slot || slot->has_value()) continue;
    const char* name = libevdev_event_code_get_name(EV_ABS, code);
    if (code == ABS_TILT_X || code == ABS_TILT_Y) {
      r.notes.push_back(std::string(name) + " has no range in the recording: tilt is left out");
      continue;
    }
    EvdevAxis a{span.first, span.second, 0, span.first};
    if (code == ABS_PRESSURE) {
      a.minimum = 0;
      a.maximum = 1023;
      while (a.maximum < span.second) a.maximum = a.maximum * 2 + 1;
    }
    if (a.maximum <= a.minimum) a.maximum = a.minimum + 1;
    *slot = a;
    r.notes.push_back(std::string(name) + " has no range in the recording: taken as " + std::to_string(a.minimum) +
                      ".." + std::to_string(a.maximum));
  }
}

Recording evdev_to_hid_recording(const EvdevRecording& r) {
  Recording out;
  RecordedDevice dev;
  dev.name = r.device.name;
  dev.phys = r.device.path;
  dev.bus = r.device.bus;
  dev.vendor_id = r.device.vendor_id;
  dev.product_id = r.device.product_id;
  dev.has_ids = r.device.vendor_id != 0 || r.device.product_id != 0;
  dev.descriptor = evdev_report_descriptor(r.device);
  out.devices.push_back(std::move(dev));
  EvdevPenState state(r.device);
  std::vector<EvdevPenFrame> frames;
  for (const EvdevEvent& e : r.events) {
    frames.clear();
    state.feed(e, frames);
    for (const EvdevPenFrame& f : frames) out.events.push_back({0, f.time_us, evdev_report(r.device, f), e.line});
  }
  out.notes = r.notes;
  return out;
}

}  // namespace inkshape::host
