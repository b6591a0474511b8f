#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "inkshape/host/pen_layout.h"
#include "inkshape/host/quirks.h"
#include "inkshape/host/usb_control.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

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

/// Vendor initialization: reads the protocol's string descriptor through `usb`, which both
/// switches the tablet to native mode and returns its real ranges.
Expected<UclogicParams> uclogic_init(UsbControl& usb, UclogicInit protocol);

/// Opens the control seam of a USB device by VID:PID (open_usb_control, or a fake in tests).
using UsbControlOpener = std::function<Expected<std::unique_ptr<UsbControl>>(std::uint16_t, std::uint16_t)>;

/// Vendor initialization when a device is opened or reopened (a replugged tablet is back in
/// firmware mode): when a matching quirk says UclogicInit, reads the protocol's string
/// descriptor through `open_control`, which switches the tablet to native mode, and keeps the raw
/// answer in `device.vendor_params`. Ok when no quirk asks for it; an error (the caller logs it
/// and goes on with the quirk's ranges) when the device cannot be reached.
Expected<void> initialize_uclogic_device(DeviceInfo& device, const std::vector<Quirk>& quirks,
                                         const UsbControlOpener& open_control);

/// Puts the ranges the tablet reported into a native-mode layout (X, Y, pressure, physical size).
void apply_uclogic_params(const UclogicParams& params, PenLayout& layout);

}  // namespace inkshape::host
