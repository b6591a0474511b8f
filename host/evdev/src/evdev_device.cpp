#include "inkshape/host/evdev/evdev_device.h"

#include <linux/input-event-codes.h>

namespace inkshape::host {

bool EvdevDevice::is_pen_tablet() const { return x && y && (has_key(BTN_TOOL_PEN) || has_key(BTN_STYLUS)); }

bool EvdevDevice::has_tool_keys() const {
  return has_key(BTN_TOOL_PEN) || has_key(BTN_TOOL_RUBBER) || has_key(BTN_TOOL_PENCIL) || has_key(BTN_TOOL_BRUSH) ||
         has_key(BTN_TOOL_AIRBRUSH);
}

}  // namespace inkshape::host
