#pragma once

#include <concepts>
#include <cstdint>
#include <span>

#include "inkshape/device_proto/firmware.h"
#include "inkshape/device_proto/status.h"

namespace inkshape::device_proto {

/// The sensor front-end seam: once per report period it delivers the pen as the digitizer's scan
/// sees it. The scripted pen (pen_script.h) is one; a coil array's scan would be another. False
/// once the sensor has nothing more to give (the end of a script).
template <class T>
concept SensorFrontEnd = requires(T& sensor, PenState& pen) {
  { sensor.scan(pen) } -> std::same_as<bool>;
};

/// The interrupt-IN endpoint seam: where an input report goes. Over UART it is framed
/// (serial_frame.h); on USB hardware it is the device stack's HID report call, for example
/// TinyUSB's tud_hid_report() (device-proto/README.md).
template <class T>
concept ReportPort = requires(T& port, std::span<const std::uint8_t> report) {
  { port.send_report(report) } -> std::same_as<Status>;
};

}  // namespace inkshape::device_proto
