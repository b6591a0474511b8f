#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string>

#include "inkshape/host/recordings/recording.h"

#include "text_lines.h"

namespace inkshape::host {

double Recording::duration_s() const {
  if (events.empty()) return 0;
  std::int64_t lo = events.front().time_us, hi = lo;
  for (const RecordedEvent& e : events) {
    lo = std::min(lo, e.time_us);
    hi = std::max(hi, e.time_us);
  }
  return static_cast<double>(hi - lo) / 1e6;
}

namespace {

Error line_error(std::size_t line, const std::string& what) {
  return make_error("line " + std::to_string(line) + ": " + what);
}

// "<decimal length> <hex bytes...>" with spaces optional between hex pairs, as the Rust reader.
Expected<std::vector<std::uint8_t>> parse_counted_bytes(std::string_view rest, std::size_t line, const char* what) {
  std::size_t n = 0;
  std::size_t i = 0;
  while (i < rest.size() && std::isdigit(static_cast<unsigned char>(rest[i]))) {
    n = n * 10 + static_cast<std::size_t>(rest[i] - '0');
    if (n > (1u << 20)) return line_error(line, std::string(what) + " length is too large");
    ++i;
  }
  if (i == 0) return line_error(line, std::string(what) + " must start with a decimal length");
  std::vector<std::uint8_t> bytes;
  bytes.reserve(n);
  int hi = -1;
  for (; i < rest.size(); ++i) {
    const char c = rest[i];
    if (c == ' ' || c == '\t') {
      if (hi >= 0) return line_error(line, std::string(what) + ": a lone hex digit");
      continue;
    }
    const int v = text::hex_digit(c);
    if (v < 0) return line_error(line, std::string(what) + ": '" + std::string(1, c) + "' is not a hex digit");
    if (hi < 0) {
      hi = v;
    } else {
      bytes.push_back(static_cast<std::uint8_t>(hi << 4 | v));
      hi = -1;
    }
  }
  if (hi >= 0) return line_error(line, std::string(what) + ": odd number of hex digits");
  if (bytes.size() != n)
    return line_error(
        line, std::string(what) + " declares " + std::to_string(n) + " bytes but has " + std::to_string(bytes.size()));
  return bytes;
}

}  // namespace

namespace {

/// An E: line's "<seconds>.<microseconds>" in microseconds, and where the bytes after it start:
/// two integers, never one float (hid-replay wrote no padding).
Expected<std::pair<std::int64_t, std::size_t>> parse_event_time(std::string_view rest, std::size_t ln) {
  std::size_t i = 0;
  std::int64_t sec = 0, usec = 0;
  std::size_t usec_digits = 0;
  while (i < rest.size() && std::isdigit(static_cast<unsigned char>(rest[i]))) {
    sec = sec * 10 + (rest[i] - '0');
    if (sec > 999999999999) return line_error(ln, "E: timestamp is too large");  // 12 digits, as usbhid-dump
    ++i;
  }
  if (i == 0 || i >= rest.size() || rest[i] != '.')
    return line_error(ln, "E: needs a timestamp <seconds>.<microseconds>");
  ++i;
  while (i < rest.size() && std::isdigit(static_cast<unsigned char>(rest[i]))) {
    if (++usec_digits > 6) return line_error(ln, "E: more than 6 microsecond digits");
    usec = usec * 10 + (rest[i] - '0');
    ++i;
  }
  if (usec_digits == 0) return line_error(ln, "E: timestamp has no microseconds");
  for (std::size_t k = usec_digits; k < 6; ++k) usec *= 10;
  return std::pair{sec * 1000000 + usec, i};
}

/// The reader's state between lines: the device that header lines and events belong to.
/// Without D: lines, a second R: starts a new device (a multi-node header written without
/// indices), and N: and I: name every device that has no name or IDs yet.
class HidRecorderReader {
 public:
  Expected<void> line(char tag, std::string_view rest, std::size_t ln) {
    switch (tag) {
      case 'D': return device_index(rest, ln);
      case 'R': return descriptor(rest, ln);
      case 'N': return name(rest);
      case 'P':
        ensure(current_);
        rec_.devices[current_].phys = std::string(rest);
        return Ok{};
      case 'I': return ids(rest, ln);
      case 'E': return event(rest, ln);
      default: return Ok{};  // unknown tags of newer writers are skipped
    }
  }
  Recording take() { return std::move(rec_); }

 private:
  void ensure(std::size_t index) {
    while (rec_.devices.size() <= index) rec_.devices.push_back({});
  }
  Expected<void> device_index(std::string_view rest, std::size_t ln) {
    std::size_t idx = 0;
    if (!text::parse_decimal(rest, idx) || idx > 255) return line_error(ln, "D: needs a device index 0..255");
    seen_d_ = true;
    current_ = idx;
    if (!header_done_)
      ensure(idx);
    else if (idx >= rec_.devices.size())
      return line_error(ln, "D: " + std::to_string(idx) + " names no device of the header");
    return Ok{};
  }
  Expected<void> descriptor(std::string_view rest, std::size_t ln) {
    if (!seen_d_ && !rec_.devices.empty() && !rec_.devices[current_].descriptor.empty()) current_ = rec_.devices.size();
    // D: indices go to 255, so a file can hold 256 devices (and what we write reads back).
    if (current_ > 255) return line_error(ln, "R: more than 256 devices in one recording");
    ensure(current_);
    auto bytes = parse_counted_bytes(rest, ln, "R:");
    if (!bytes) return bytes.error();
    if (bytes->empty()) return line_error(ln, "R: descriptor is empty");
    rec_.devices[current_].descriptor = std::move(*bytes);
    return Ok{};
  }
  Expected<void> name(std::string_view rest) {
    ensure(current_);
    if (seen_d_) {
      rec_.devices[current_].name = std::string(rest);
      return Ok{};
    }
    for (RecordedDevice& d : rec_.devices)
      if (d.name.empty()) d.name = std::string(rest);
    return Ok{};
  }
  Expected<void> ids(std::string_view rest, std::size_t ln) {
    ensure(current_);
    unsigned bus = 0, vid = 0, pid = 0;
    if (!text::parse_hex_triple(rest, bus, vid, pid) || bus > 0xFFFF || vid > 0xFFFF || pid > 0xFFFF)
      return line_error(ln, "I: needs \"<bus> <vendor> <product>\" in hex");
    auto assign = [&](RecordedDevice& d) {
      d.bus = static_cast<std::uint16_t>(bus);
      d.vendor_id = static_cast<std::uint16_t>(vid);
      d.product_id = static_cast<std::uint16_t>(pid);
      d.has_ids = true;
    };
    if (seen_d_)
      assign(rec_.devices[current_]);
    else
      for (RecordedDevice& d : rec_.devices)
        if (!d.has_ids) assign(d);
    return Ok{};
  }
  Expected<void> event(std::string_view rest, std::size_t ln) {
    header_done_ = true;
    ensure(current_);
    auto time = parse_event_time(rest, ln);
    if (!time) return time.error();
    auto bytes = parse_counted_bytes(text::trim(rest.substr(time->second)), ln, "E:");
    if (!bytes) return bytes.error();
    if (bytes->empty()) return line_error(ln, "E: report is empty");
    rec_.events.push_back({current_, time->first, std::move(*bytes), ln});
    return Ok{};
  }

  Recording rec_;
  std::size_t current_ = 0;
  bool seen_d_ = false;
  bool header_done_ = false;
};

}  // namespace

Expected<Recording> parse_hid_recording(std::string_view text) {
  HidRecorderReader reader;
  text::Lines lines(text);
  std::string_view raw;
  while (lines.next(raw)) {
    const std::size_t ln = lines.number();
    const std::string_view line = text::trim(raw);
    if (line.empty() || line.front() == '#') continue;
    if (line.size() < 2 || line[1] != ':' || !std::isalpha(static_cast<unsigned char>(line[0])))
      return line_error(ln, "not a hid-recorder line (expected a tag such as \"E:\" or a '#' comment)");
    if (auto r = reader.line(line[0], text::trim(line.substr(2)), ln); !r) return r.error();
  }
  Recording rec = reader.take();
  if (rec.devices.empty()) return make_error("not a hid-recorder file: no R:, N:, I: or E: line");
  return rec;
}

std::string write_hid_recording(const Recording& rec) {
  std::string out;
  char buf[64];
  auto hex_bytes = [&](const std::vector<std::uint8_t>& b) {
    for (std::uint8_t x : b) {
      std::snprintf(buf, sizeof buf, " %02x", x);
      out += buf;
    }
  };
  const bool multi = rec.devices.size() > 1;
  for (std::size_t i = 0; i < rec.devices.size(); ++i) {
    const RecordedDevice& d = rec.devices[i];
    if (multi) out += "D: " + std::to_string(i) + "\n";
    if (!d.name.empty()) out += "# " + d.name + "\n";
    // A capture without its descriptor (a usbhid-dump of reports only) has no R: line; the
    // descriptor then comes from --descriptor when it is replayed.
    if (!d.descriptor.empty()) {
      out += "R: " + std::to_string(d.descriptor.size());
      hex_bytes(d.descriptor);
      out += "\n";
    }
    out += "N: " + d.name + "\n";
    if (!d.phys.empty()) out += "P: " + d.phys + "\n";
    std::snprintf(buf, sizeof buf, "I: %x %04x %04x\n", d.bus, d.vendor_id, d.product_id);
    out += buf;
  }
  std::size_t last_device = static_cast<std::size_t>(-1);
  for (const RecordedEvent& e : rec.events) {
    if (multi && e.device != last_device) {
      out += "D: " + std::to_string(e.device) + "\n";
      last_device = e.device;
    }
    const std::int64_t t = e.time_us < 0 ? 0 : e.time_us;
    std::snprintf(buf, sizeof buf, "E: %06lld.%06lld %zu", static_cast<long long>(t / 1000000),
                  static_cast<long long>(t % 1000000), e.bytes.size());
    out += buf;
    hex_bytes(e.bytes);
    out += "\n";
  }
  return out;
}

DeviceInfo recorded_device_info(const Recording& rec, std::size_t index, const RecordedDeviceOverrides& overrides) {
  const RecordedDevice& d = rec.devices[index];
  DeviceInfo info;
  info.name = d.name;
  info.path = "trace#" + std::to_string(index);
  info.bus = d.bus;
  info.vendor_id = d.vendor_id;
  info.product_id = d.product_id;
  info.interface = d.interface;
  info.report_descriptor = overrides.descriptor ? *overrides.descriptor : d.descriptor;
  if (overrides.vendor_id) {
    info.vendor_id = *overrides.vendor_id;
    info.product_id = overrides.product_id.value_or(0);
  }
  return info;
}

}  // namespace inkshape::host
