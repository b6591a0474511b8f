#pragma once

#include <cstdint>
#include <span>

#include "inkshape/host/hid/pen_layout.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

/// The UC-Logic vendor initialization a tablet needs (a quirk's UclogicInit; hidapi/uclogic_init.h
/// performs it on the device).
enum class UclogicInit { none, v1, v2 };

/// The string descriptor index that holds a protocol's parameters: 0x64 for v1, 0xC8 for v2.
std::uint8_t uclogic_params_index(UclogicInit protocol);

/// The pen parameters a UC-Logic tablet (Huion, Gaomon, XP-Pen, Ugee) returns in a vendor string
/// descriptor: 0x64 for protocol v1, 0xC8 for v2 (kernel hid-uclogic-params.c).
struct UclogicParams {
  UclogicInit protocol = UclogicInit::none;
  std::uint32_t x_max = 0, y_max = 0;
  std::uint16_t pressure_max = 0;
  std::uint16_t resolution_lpi = 0;  // lines per inch; 0 when the tablet does not say
  double width_mm() const { return resolution_lpi ? x_max * 25.4 / resolution_lpi : 0; }
  double height_mm() const { return resolution_lpi ? y_max * 25.4 / resolution_lpi : 0; }
};

/// Parses a raw string descriptor (bLength, 0x03, payload) as v1 (0x64: X le16 @2, Y le16 @4,
/// pressure le16 @8, resolution le16 @10) or v2 (0xC8: X le24 @2, Y le24 @5, pressure le16 @8,
/// resolution le16 @10). Rejects answers that are only UTF-16 text: tablets such as the XP-Pen
/// Deco 03 return their name for any unknown index.
Expected<UclogicParams> parse_uclogic_params(std::span<const std::uint8_t> descriptor, UclogicInit protocol);

/// Puts the ranges the tablet reported into a native-mode layout (X, Y, pressure, physical size).
void apply_uclogic_params(const UclogicParams& params, PenLayout& layout);

}  // namespace inkshape::host
