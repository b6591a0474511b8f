#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace inkshape::device_proto {

/// USB identity of the reference tablet (pid.codes test VID/PID range).
inline constexpr std::uint16_t kVendorId = 0x1209;
inline constexpr std::uint16_t kProductId = 0x1e55;
inline constexpr const char* kProductName = "inkshape reference pen tablet";

/// Report IDs the firmware uses.
inline constexpr std::uint8_t kPenReportId = 1;
inline constexpr std::uint8_t kCapabilitiesReportId = 2;

/// Sensor geometry: 200 x 125 mm active area at 160 logical units per millimetre.
inline constexpr std::uint16_t kUnitsPerMm = 160;
inline constexpr std::uint16_t kLogicalMaxX = 32000;
inline constexpr std::uint16_t kLogicalMaxY = 20000;
/// 13-bit pressure sensor.
inline constexpr std::uint16_t kPressureMax = 8191;
/// Mechanical tilt range of the pen, degrees.
inline constexpr std::int8_t kTiltMaxDegrees = 60;

/// The HID report descriptor the firmware presents: a Digitizers-page Pen application
/// collection (report 1) plus a capabilities feature report (report 2).
std::span<const std::uint8_t> report_descriptor();

}  // namespace inkshape::device_proto
