#include "inkshape/host/evdev/evdev_pen_state.h"

#include <linux/input-event-codes.h>

namespace inkshape::host {

EvdevPenState::EvdevPenState(const EvdevDevice& device) : always_in_proximity_(!device.has_tool_keys()) {
  if (device.x) axes_.x = device.x->value;
  if (device.y) axes_.y = device.y->value;
  if (device.pressure) axes_.pressure = device.pressure->value;
  if (device.tilt_x) axes_.tilt_x = device.tilt_x->value;
  if (device.tilt_y) axes_.tilt_y = device.tilt_y->value;
}

void EvdevPenState::key(std::uint16_t code, bool down) {
  switch (code) {
    case BTN_TOOL_PEN:
    case BTN_TOOL_PENCIL:
    case BTN_TOOL_BRUSH:
    case BTN_TOOL_AIRBRUSH:
      pen_down_ = down;
      if (down) pressed_last_ = Tool::pen;
      break;
    case BTN_TOOL_RUBBER:
      rubber_down_ = down;
      if (down) pressed_last_ = Tool::rubber;
      break;
    case BTN_TOUCH: axes_.touch = down; break;
    case BTN_STYLUS: axes_.barrel = down; break;
    case BTN_STYLUS2: axes_.secondary_barrel = down; break;
    default: break;
  }
  // A released tool hands proximity to the other one if it is still held.
  if (pressed_last_ == Tool::pen && !pen_down_) pressed_last_ = rubber_down_ ? Tool::rubber : Tool::none;
  if (pressed_last_ == Tool::rubber && !rubber_down_) pressed_last_ = pen_down_ ? Tool::pen : Tool::none;
}

EvdevPenFrame EvdevPenState::frame(std::int64_t time_us, Tool tool) const {
  EvdevPenFrame f = axes_;
  f.time_us = time_us;
  f.in_range = tool != Tool::none;
  f.rubber = tool == Tool::rubber;
  return f;
}

void EvdevPenState::report(std::int64_t time_us, std::vector<EvdevPenFrame>& out) {
  const Tool now = always_in_proximity_ ? Tool::pen : pressed_last_;
  if (tool_ != Tool::none && now != tool_) {
    // The old tool leaves first, with nothing pressed (libinput's forced proximity out).
    EvdevPenFrame leaving = frame(time_us, tool_);
    leaving.in_range = false;
    leaving.touch = leaving.barrel = leaving.secondary_barrel = false;
    out.push_back(leaving);
  }
  tool_ = now;
  if (tool_ != Tool::none) out.push_back(frame(time_us, tool_));
}

void EvdevPenState::feed(const EvdevEvent& e, std::vector<EvdevPenFrame>& out) {
  if (e.type == EV_SYN && e.code == SYN_DROPPED) {
    dropping_ = true;
    return;
  }
  if (e.type == EV_SYN && e.code == SYN_REPORT) {
    if (!dropping_) report(e.time_us, out);
    dropping_ = false;
    return;
  }
  if (dropping_) return;
  if (e.type == EV_KEY) {
    key(e.code, e.value != 0);
  } else if (e.type == EV_ABS) {
    switch (e.code) {
      case ABS_X: axes_.x = e.value; break;
      case ABS_Y: axes_.y = e.value; break;
      case ABS_PRESSURE: axes_.pressure = e.value; break;
      case ABS_TILT_X: axes_.tilt_x = e.value; break;
      case ABS_TILT_Y: axes_.tilt_y = e.value; break;
      default: break;
    }
  }
}

}  // namespace inkshape::host
