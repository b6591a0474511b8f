#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "inkshape/host/pen/device_info.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

/// One HID node of a recording (a `D:` block of hid-recorder, an interface of usbhid-dump).
struct RecordedDevice {
  std::string name;
  std::string phys;
  std::uint16_t bus = 3;
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  bool has_ids = false;
  std::vector<std::uint8_t> descriptor;  // empty when the recording has none
  int interface = -1;                    // usbhid-dump's interface number, -1 when unknown
};

/// One input report as read from hidraw, with its time since the start of the recording.
struct RecordedEvent {
  std::size_t device = 0;
  std::int64_t time_us = 0;
  std::vector<std::uint8_t> bytes;
  std::size_t line = 0;  // 1-based line in the file it came from
};

struct Recording {
  std::vector<RecordedDevice> devices;
  std::vector<RecordedEvent> events;
  /// What the reader had to guess (an evdev axis without a range), for the caller to show.
  std::vector<std::string> notes;
  double duration_s() const;
};

/// Reads hid-tools' hid-recorder text format (docs/trace_formats.md §1): several devices,
/// comments, unpadded timestamps and IDs, glued hex pairs; unknown `X:` tags are skipped for
/// forward compatibility. Any other line, a wrong byte count or bad hex is an error naming the line.
Expected<Recording> parse_hid_recording(std::string_view text);

/// Writes the hid-recorder format that hid-tools reads: `D:` blocks when there are several
/// devices, `R:`, `N:`, `P:`, `I:`, then `E:` lines with zero-padded timestamps.
std::string write_hid_recording(const Recording& recording);

/// Reads a usbhid-dump capture (`BUS:DEV:IFACE:STREAM time` or `IFACE:STREAM time` headers,
/// upper-case hex lines); DESCRIPTOR blocks become the interface's descriptor. Interfaces become
/// devices; times are made relative to the first block.
Expected<Recording> parse_usbhid_dump(std::string_view text);

/// Which text format a trace is in, sniffed from its lines.
enum class TraceFormat { hid_recorder, usbhid_dump, evemu, evdev_dump, libinput_record, unknown };
TraceFormat detect_trace_format(std::string_view text);

/// Parses a trace of any supported format. Kernel input event recordings (evemu, DIGImend's
/// evdev-dump, libinput record) become the HID trace of the digitizer they are presented as (evdev_recording.h);
/// an unknown format is a clear error.
Expected<Recording> parse_trace(std::string_view text);

/// What replaces a recorded device's own identity when it is played or decoded.
struct RecordedDeviceOverrides {
  /// Replaces every device's descriptor (usbhid-dump captures of one interface, traces without R:).
  std::optional<std::vector<std::uint8_t>> descriptor;
  /// Sets VID:PID where the trace has none (usbhid-dump), so that quirks can match.
  std::optional<std::uint16_t> vendor_id, product_id;
};

/// The DeviceInfo of device `index` of a recording (path "trace#N"), with the overrides applied.
DeviceInfo recorded_device_info(const Recording& recording, std::size_t index,
                                const RecordedDeviceOverrides& overrides = {});

}  // namespace inkshape::host
