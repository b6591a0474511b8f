#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "inkshape/host/evdev/evdev_device.h"
#include "inkshape/host/recordings/recording.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

/// A recording of one evdev node: what it is and the events it sent.
struct EvdevRecording {
  EvdevDevice device;
  std::vector<EvdevEvent> events;
  /// What the reader had to guess (an axis with no absinfo), for the caller to show.
  std::vector<std::string> notes;

  /// Adds every key the events use to the device's keys: a node cannot send a key it lacks, and
  /// some recordings (evdev-dump) declare none.
  void add_keys_used();
};

/// Reads evemu-record text (docs/trace_formats.md §2): `N:`, `I:`, `P:`, `B:` and `A:` header
/// lines, `E: <sec>.<usec> <type> <code> <value>` events. A recording shortened to its `#`
/// description (evemu writes the device's codes and ranges there too, as on the linuxwacom wiki)
/// is read from that description. Errors name the line.
Expected<EvdevRecording> parse_evemu(std::string_view text);

/// Reads DIGImend's evdev-dump text (docs/trace_formats.md §2): `<node> <sec>.<usec> <EV_TYPE>
/// <CODE> <0xVALUE>` lines with libevdev's names. The format has no header, so the node's keys
/// are the ones its events use. Its times are the wall clock's, made relative to the first event;
/// an event before the one above it (the clock was set back) keeps that one's time, with a note.
Expected<EvdevRecording> parse_evdev_dump(std::string_view text);

/// Writes evemu-record text that evemu-play and parse_evemu read: `N:`, `I:`, `P:`, `B:` for
/// the keys and `A:` for the pen axes, then the events with evemu's comments.
std::string write_evemu(const EvdevRecording& recording);

/// Fills the pen axes a recording has no range for from the values its events take, and says so
/// in `notes`: X and Y span the values seen; pressure reaches the smallest 2^k - 1 of at least
/// 1023 above them (tablets' pressure ranges are powers of two; guessing the largest value seen
/// would make a hovering pen's light pressure a full press). Tilt without a range is left out:
/// no guess of its degrees would be better than none.
void guess_missing_axes(EvdevRecording& recording);

/// The recording as the HID trace model (evdev_reports.h): one device with the synthesized
/// descriptor and one report per frame that EvdevPenState gives, so that everything that plays
/// or decodes HID traces plays it.
Recording evdev_to_hid_recording(const EvdevRecording& recording);

}  // namespace inkshape::host
