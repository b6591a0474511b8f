#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>

namespace inkshape::host {

/// One kernel input event (struct input_event without the kernel's types), as a node or a
/// recording gives it.
struct EvdevEvent {
  std::int64_t time_us = 0;
  std::uint16_t type = 0;  // EV_SYN, EV_KEY, EV_ABS, ... (linux/input-event-codes.h)
  std::uint16_t code = 0;
  std::int32_t value = 0;
  std::size_t line = 0;  // recordings: the 1-based line it came from
};

/// An absolute axis's range (struct input_absinfo). `resolution` is in units per millimetre for
/// ABS_X/ABS_Y and units per radian for tilt (linux Documentation/input/event-codes.rst); 0 when
/// the driver does not say.
struct EvdevAxis {
  std::int32_t minimum = 0;
  std::int32_t maximum = 0;
  std::int32_t resolution = 0;
  std::int32_t value = 0;  // the axis's value when the node was opened

  friend bool operator==(const EvdevAxis&, const EvdevAxis&) = default;
};

/// What inkshape knows of an evdev node: identity, the axes a pen needs and the keys it has.
struct EvdevDevice {
  std::string name;
  std::string path;  // /dev/input/eventN, or "trace:FILE"
  std::uint16_t bus = 3, vendor_id = 0, product_id = 0;
  std::optional<EvdevAxis> x, y, pressure, tilt_x, tilt_y;
  std::set<std::uint16_t> keys;  // the EV_KEY codes the node can send
  bool direct = false;           // INPUT_PROP_DIRECT: a screen tablet, drawn on where it shows

  bool has_key(std::uint16_t code) const { return keys.count(code) != 0; }
  /// The pen axis an ABS_ code fills (X, Y, pressure, tilt), or null for one a pen does not use;
  /// for the readers of recordings, which meet the axes by code.
  std::optional<EvdevAxis>* pen_axis(unsigned code);
  /// A pen tablet as udev's input_id builtin and libinput see one: absolute X and Y and a pen
  /// tool (BTN_TOOL_PEN) or a stylus button.
  bool is_pen_tablet() const;
  /// Whether the node announces its tools (BTN_TOOL_PEN or BTN_TOOL_RUBBER): then the pen is in
  /// proximity only between a tool's press and release; otherwise whenever it reports.
  bool has_tool_keys() const;
};

}  // namespace inkshape::host
