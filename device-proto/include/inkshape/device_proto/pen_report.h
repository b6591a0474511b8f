#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "inkshape/device_proto/status.h"

namespace inkshape::device_proto {

/// One pen input report (report ID 1) as the firmware sends it, in logical units.
struct PenReport {
  bool tip = false;
  bool barrel = false;
  bool secondary_barrel = false;
  bool invert = false;
  bool eraser = false;
  bool in_range = false;
  std::uint16_t x = 0;
  std::uint16_t y = 0;
  std::uint16_t pressure = 0;
  std::int8_t tilt_x = 0;
  std::int8_t tilt_y = 0;

  friend constexpr bool operator==(const PenReport&, const PenReport&) = default;
};

/// Bytes on the wire, report ID included: id, buttons, X, Y, pressure (le16), tilt X, tilt Y (s8).
inline constexpr std::size_t kPenReportSize = 10;

/// Writes `r` into `out` (at least kPenReportSize bytes); rejects values outside the descriptor's ranges.
Status encode_pen_report(const PenReport& r, std::span<std::uint8_t> out);

/// Reads a pen report back; `in` must be exactly kPenReportSize bytes starting with report ID 1.
Status decode_pen_report(std::span<const std::uint8_t> in, PenReport& out);

}  // namespace inkshape::device_proto
