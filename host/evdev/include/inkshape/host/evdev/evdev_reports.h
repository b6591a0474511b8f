#pragma once

#include <cstdint>
#include <vector>

#include "inkshape/host/pen/device_info.h"
#include "inkshape/host/evdev/evdev_device.h"
#include "inkshape/host/evdev/evdev_pen_state.h"

namespace inkshape::host {

/// An evdev pen is presented to the rest of the host as the HID digitizer it would be if it
/// spoke the standard protocol (docs/trace_formats.md §2): a report descriptor made from the
/// node's axes, and one input report per frame. So the kernel's decoding of a vendor protocol
/// (Wacom, hid-uclogic) meets the same pipeline, recordings, `info` and daemon as a hidraw pen,
/// with no second path to keep in step.
///
/// The descriptor is one Digitizers / Pen application without report IDs:
/// - a byte of switches: Tip Switch and Eraser only when the node has no ABS_PRESSURE (libinput
///   then takes contact from BTN_TOUCH; with pressure it ignores BTN_TOUCH and uses the pressure
///   thresholds, which the normalizer applies), Barrel, Secondary Barrel, Invert (the rubber in
///   proximity) and In Range (only when the node has tool keys);
/// - X and Y (32 bits, with physical size from the resolution in units/mm), Tip Pressure, and
///   X/Y Tilt in degrees (units/radian when the resolution says so and the range is centred on
///   0; otherwise libinput's default of -64..64 degrees over the range).
std::vector<std::uint8_t> evdev_report_descriptor(const EvdevDevice& device);

/// The input report of evdev_report_descriptor(device) for one frame.
std::vector<std::uint8_t> evdev_report(const EvdevDevice& device, const EvdevPenFrame& frame);

/// The device as a PenSource lists it: identity, path and the synthesized descriptor.
DeviceInfo evdev_device_info(const EvdevDevice& device);

}  // namespace inkshape::host
