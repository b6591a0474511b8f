#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "inkshape/host/hid/uclogic_params.h"
#include "inkshape/host/hidapi/usb_control.h"
#include "inkshape/host/pen/device_info.h"
#include "inkshape/host/pen/quirks.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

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

}  // namespace inkshape::host
