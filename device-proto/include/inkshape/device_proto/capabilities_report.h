#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "inkshape/device_proto/status.h"

namespace inkshape::device_proto {

/// Feature report 2: what the host may ask the tablet about itself.
struct Capabilities {
  std::uint16_t units_per_mm = 0;
  std::uint16_t report_rate_hz = 0;
  std::uint16_t firmware_version = 0;  // major << 8 | minor

  friend constexpr bool operator==(const Capabilities&, const Capabilities&) = default;
};

inline constexpr std::size_t kCapabilitiesReportSize = 7;

/// Writes the capabilities feature report (report ID included) into `out`.
Status encode_capabilities(const Capabilities& c, std::span<std::uint8_t> out);

/// Reads a capabilities feature report.
Status decode_capabilities(std::span<const std::uint8_t> in, Capabilities& out);

}  // namespace inkshape::device_proto
