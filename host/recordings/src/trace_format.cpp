#include <sstream>
#include <string>

#include "inkshape/host/recordings/evdev_recording.h"
#include "inkshape/host/recordings/libinput_record.h"
#include "inkshape/host/recordings/recording.h"

#include "text_lines.h"

namespace inkshape::host {

TraceFormat detect_trace_format(std::string_view text_in) {
  text::Lines lines(text_in);
  std::string_view raw;
  int checked = 0;
  while (lines.next(raw) && checked < 200) {
    const std::string_view line = text::trim(raw);
    if (line.empty()) continue;
    if (line.starts_with("# EVEMU")) return TraceFormat::evemu;
    if (line.starts_with("# libinput record")) return TraceFormat::libinput_record;
    if (line.front() == '#') continue;
    ++checked;
    if (line.starts_with("version:") || line.starts_with("ndevices:") || line.starts_with("devices:"))
      return TraceFormat::libinput_record;
    if (line.starts_with("/dev/input/event")) return TraceFormat::evdev_dump;
    if (line.find(":STREAM") != std::string_view::npos || line.find(":DESCRIPTOR") != std::string_view::npos)
      return TraceFormat::usbhid_dump;
    if (line.starts_with("B:") || line.starts_with("A:")) return TraceFormat::evemu;
    if (line.starts_with("R:")) return TraceFormat::hid_recorder;
    if (line.starts_with("E:")) {
      // evemu: exactly four fields after E: (time, type, code, value); hid-recorder: a byte count
      // equal to the number of bytes that follow.
      std::istringstream in{std::string(line.substr(2))};
      std::string t, count;
      in >> t >> count;
      std::size_t n = 0, tokens = 0;
      std::string tok;
      while (in >> tok && tok != "#") ++tokens;
      if (text::parse_decimal(count, n) && n == tokens) return TraceFormat::hid_recorder;
      if (count.size() == 4 && tokens == 2) return TraceFormat::evemu;
      return TraceFormat::hid_recorder;
    }
    if (line.starts_with("N:") || line.starts_with("I:") || line.starts_with("D:") || line.starts_with("P:")) continue;
  }
  return checked == 0 ? TraceFormat::hid_recorder : TraceFormat::unknown;
}

namespace {

/// A kernel event recording as the HID trace of its digitizer, its missing ranges guessed.
Expected<Recording> evdev_trace(Expected<EvdevRecording> rec, const std::string& format) {
  if (!rec) return make_error(format + " recording: " + rec.error().message);
  guess_missing_axes(*rec);
  if (!rec->device.x || !rec->device.y)
    return make_error("the node of this " + format + " recording sends no ABS_X and ABS_Y: not a pen");
  return evdev_to_hid_recording(*rec);
}

}  // namespace

Expected<Recording> parse_trace(std::string_view text) {
  switch (detect_trace_format(text)) {
    case TraceFormat::hid_recorder: return parse_hid_recording(text);
    case TraceFormat::usbhid_dump: return parse_usbhid_dump(text);
    case TraceFormat::evemu: return evdev_trace(parse_evemu(text), "evemu");
    case TraceFormat::evdev_dump: return evdev_trace(parse_evdev_dump(text), "evdev-dump");
    case TraceFormat::libinput_record: return evdev_trace(parse_libinput_record(text), "libinput record");
    case TraceFormat::unknown: break;
  }
  return make_error(
      "unknown trace format: expected hid-recorder (R:/N:/I:/E: lines), usbhid-dump (IFACE:STREAM blocks), evemu "
      "(E: <time> <type> <code> <value>), evdev-dump (/dev/input/eventN <time> EV_... lines) or libinput record "
      "(YAML: version: 1, devices:)");
}

}  // namespace inkshape::host
