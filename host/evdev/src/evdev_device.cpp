#include "inkshape/host/evdev/evdev_device.h"

#include <linux/input-event-codes.h>

namespace inkshape::host {

std::optional<EvdevAxis>* EvdevDevice::pen_axis(unsigned code) {
  switch (code) {
    case ABS_X: return &x;
    case ABS_Y: return &y;
    case ABS_PRESSURE: return &pressure;
    case ABS_TILT_X: return &tilt_x;
    case ABS_TILT_Y: return &tilt_y;
    default: return nullptr;
  }
}

bool EvdevDevice::is_pen_tablet() const { return x && y && (has_key(BTN_TOOL_PEN) || has_key(BTN_STYLUS)); }

bool EvdevDevice::has_tool_keys() const {
  return has_key(BTN_TOOL_PEN) || has_key(BTN_TOOL_RUBBER) || has_key(BTN_TOOL_PENCIL) || has_key(BTN_TOOL_BRUSH) ||
         has_key(BTN_TOOL_AIRBRUSH);
}

}  // namespace inkshape::host
