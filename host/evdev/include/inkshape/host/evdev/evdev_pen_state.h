#pragma once

#include <cstdint>
#include <vector>

#include "inkshape/host/evdev/evdev_device.h"

namespace inkshape::host {

/// The pen as one evdev frame (the events up to a SYN_REPORT) leaves it.
struct EvdevPenFrame {
  std::int64_t time_us = 0;
  bool in_range = false;
  bool rubber = false;                            // the eraser end (BTN_TOOL_RUBBER)
  bool touch = false;                             // BTN_TOUCH
  bool barrel = false, secondary_barrel = false;  // BTN_STYLUS, BTN_STYLUS2
  std::int32_t x = 0, y = 0, pressure = 0, tilt_x = 0, tilt_y = 0;

  friend bool operator==(const EvdevPenFrame&, const EvdevPenFrame&) = default;
};

/// libinput's proximity and tool rules for a tablet's evdev node (libinput evdev-tablet.c), as a
/// pure state machine: events in, one pen frame per SYN_REPORT out.
/// - A node with tool keys is in proximity from a BTN_TOOL_* press to its release; frames
///   outside proximity are not pen data and give nothing, and the release gives one frame with
///   `in_range` false.
/// - A node without tool keys is in proximity whenever it reports (libinput's fake proximity).
/// - A tool pressed while another is still in proximity (the NuVision Solo 10 sends
///   BTN_TOOL_RUBBER without releasing BTN_TOOL_PEN) takes over: the old tool first leaves
///   proximity in a frame of its own, as libinput forces a proximity out for it.
/// - SYN_DROPPED: the events up to and including the next SYN_REPORT are discarded (kernel
///   Documentation/input/event-codes.rst); a live source resyncs the state through libevdev.
/// - BTN_TOOL_MOUSE, BTN_TOOL_LENS and finger tools are not pens and are ignored.
class EvdevPenState {
 public:
  explicit EvdevPenState(const EvdevDevice& device);

  /// Feeds one event; appends the frames it completes.
  void feed(const EvdevEvent& event, std::vector<EvdevPenFrame>& out);

  bool in_proximity() const { return tool_ != Tool::none; }

 private:
  enum class Tool { none, pen, rubber };
  void key(std::uint16_t code, bool down);
  void report(std::int64_t time_us, std::vector<EvdevPenFrame>& out);
  EvdevPenFrame frame(std::int64_t time_us, Tool tool) const;

  bool always_in_proximity_ = false;
  bool dropping_ = false;
  bool pen_down_ = false, rubber_down_ = false;  // tool keys held
  Tool tool_ = Tool::none;                       // the tool in proximity, after the last frame
  Tool pressed_last_ = Tool::none;               // the tool pressed most recently and still held
  EvdevPenFrame axes_;                           // current axis and button values
};

}  // namespace inkshape::host
