#include "inkshape/host/recordings/libinput_record.h"

#include <linux/input-event-codes.h>
#include <limits>
#include <optional>
#include <string>
#include <vector>
#include <yaml-cpp/yaml.h>

namespace inkshape::host {

namespace {

/// A value the format does not allow, with the line it is on (1-based, 0 when unknown).
struct BadValue {
  std::size_t line;
  std::string what;
};

/// `map[key]`, or a null node when `map` is not a map or lacks the key (yaml-cpp's own lookup
/// gives an invalid node there, which throws when asked its type).
template <class Key>
YAML::Node child(const YAML::Node& map, const Key& key) {
  if (!map.IsMap()) return YAML::Node();
  const YAML::Node n = map[key];
  return n.IsDefined() ? n : YAML::Node();
}

std::size_t line_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line < 0 ? 0 : static_cast<std::size_t>(m.line) + 1;
}

/// A decimal integer in [lo, hi], or BadValue naming `what`.
long long integer(const YAML::Node& n, const char* what, long long lo, long long hi) {
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v) || v < lo || v > hi)
    throw BadValue{line_of(n), std::string(what) + " must be an integer in " + std::to_string(lo) + ".." +
                                   std::to_string(hi)};
  return v;
}

std::int32_t int32(const YAML::Node& n, const char* what) {
  return static_cast<std::int32_t>(
      integer(n, what, std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max()));
}

/// `absinfo: {code: [min, max, fuzz, flat, resolution]}`: the pen's axes.
void read_absinfo(const YAML::Node& absinfo, EvdevDevice& d) {
  if (!absinfo.IsMap()) return;
  for (const auto& entry : absinfo) {
    const auto code = static_cast<unsigned>(integer(entry.first, "an absinfo code", 0, ABS_MAX));
    const YAML::Node& v = entry.second;
    if (!v.IsSequence() || v.size() < 5)
      throw BadValue{line_of(v), "absinfo needs [min, max, fuzz, flat, resolution]"};
    const EvdevAxis axis{int32(v[0], "min"), int32(v[1], "max"), int32(v[4], "resolution"), 0};
    if (auto* slot = d.pen_axis(code)) *slot = axis;
  }
}

/// A device's `evdev` dictionary: name, id [bus, vendor, product, version], codes, absinfo,
/// properties.
EvdevDevice read_device(const YAML::Node& device) {
  EvdevDevice d;
  if (const YAML::Node node = child(device, "node"); node.IsScalar()) d.path = node.Scalar();
  const YAML::Node evdev = child(device, "evdev");
  if (!evdev.IsMap()) throw BadValue{line_of(device), "a device needs its evdev dictionary"};
  if (const YAML::Node name = child(evdev, "name"); name.IsScalar()) d.name = name.Scalar();
  if (const YAML::Node id = child(evdev, "id"); id.IsSequence() && id.size() >= 3) {
    d.bus = static_cast<std::uint16_t>(integer(id[0], "the bus", 0, 0xffff));
    d.vendor_id = static_cast<std::uint16_t>(integer(id[1], "the vendor", 0, 0xffff));
    d.product_id = static_cast<std::uint16_t>(integer(id[2], "the product", 0, 0xffff));
  }
  if (const YAML::Node keys = child(child(evdev, "codes"), EV_KEY); keys.IsSequence())
    for (const auto& k : keys) d.keys.insert(static_cast<std::uint16_t>(integer(k, "a key code", 0, KEY_MAX)));
  read_absinfo(child(evdev, "absinfo"), d);
  if (const YAML::Node props = child(evdev, "properties"); props.IsSequence())
    for (const auto& p : props)
      if (integer(p, "a property", 0, INPUT_PROP_MAX) == INPUT_PROP_DIRECT) d.direct = true;
  if (d.name.empty()) d.name = d.path.empty() ? "libinput recording" : "libinput recording of " + d.path;
  return d;
}

/// `[sec, usec, type, code, value]`.
EvdevEvent read_event(const YAML::Node& e) {
  if (!e.IsSequence() || e.size() != 5) throw BadValue{line_of(e), "an evdev event is [sec, usec, type, code, value]"};
  EvdevEvent out;
  out.time_us = integer(e[0], "sec", 0, std::numeric_limits<std::int64_t>::max() / 1'000'000 - 1) * 1'000'000 +
                integer(e[1], "usec", 0, 999'999);
  out.type = static_cast<std::uint16_t>(integer(e[2], "the type", 0, EV_MAX));
  out.code = static_cast<std::uint16_t>(integer(e[3], "the code", 0, KEY_MAX));
  out.value = int32(e[4], "the value");
  out.line = line_of(e);
  return out;
}

/// `events: [{evdev: [...]}, {libinput: [...]}, ...]`: the evdev frames, in order.
std::vector<EvdevEvent> read_events(const YAML::Node& events) {
  std::vector<EvdevEvent> out;
  if (!events.IsSequence()) return out;
  for (const auto& entry : events) {
    const YAML::Node frame = child(entry, "evdev");
    if (!frame.IsSequence()) continue;
    for (const auto& e : frame) out.push_back(read_event(e));
  }
  return out;
}

/// How much a device looks like the pen of a tablet: a pen tool (2), or a pen tablet that is not
/// the tablet's pad (1; pads have BTN_0 and, on Wacom, BTN_STYLUS with X and Y), or not at all.
int pen_rank(const EvdevDevice& d) {
  if (!d.is_pen_tablet()) return 0;
  if (d.has_key(BTN_TOOL_PEN)) return 2;
  return d.has_key(BTN_0) ? 0 : 1;
}

/// The document's pen tablet (the first of the best rank), with a note when it had other devices.
Expected<EvdevRecording> pick_pen(const YAML::Node& devices) {
  std::optional<std::size_t> best;
  int best_rank = 0;
  std::vector<EvdevDevice> seen;
  for (std::size_t i = 0; i < devices.size(); ++i) {
    seen.push_back(read_device(devices[i]));
    if (const int rank = pen_rank(seen.back()); rank > best_rank) best = i, best_rank = rank;
  }
  if (!best) {
    std::string names;
    for (const EvdevDevice& d : seen) names += (names.empty() ? "\"" : ", \"") + d.name + "\"";
    return make_error("no device of this libinput recording is a pen tablet (ABS_X, ABS_Y and a pen tool): " + names);
  }
  EvdevRecording r;
  r.device = seen[*best];
  r.events = read_events(child(devices[*best], "events"));
  r.add_keys_used();
  if (seen.size() > 1)
    r.notes.push_back("the recording has " + std::to_string(seen.size()) + " devices: playing \"" + r.device.name +
                      "\" (" + r.device.path + ")");
  return r;
}

Expected<EvdevRecording> read_document(const YAML::Node& doc) {
  const YAML::Node version_node = child(doc, "version");
  if (version_node.IsNull()) return make_error("not a libinput recording: no version key");
  const long long version = integer(version_node, "the version", 0, std::numeric_limits<int>::max());
  if (version != 1)
    return make_error("libinput recording version " + std::to_string(version) + ": this reader knows version 1");
  const YAML::Node devices = child(doc, "devices");
  if (!devices.IsSequence() || devices.size() == 0) return make_error("the libinput recording has no devices");
  return pick_pen(devices);
}

}  // namespace

Expected<EvdevRecording> parse_libinput_record(std::string_view text) {
  try {
    return read_document(YAML::Load(std::string(text)));
  } catch (const BadValue& bad) {
    return make_error("line " + std::to_string(bad.line) + ": " + bad.what);
  } catch (const YAML::Exception& e) {
    return make_error("line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

}  // namespace inkshape::host
