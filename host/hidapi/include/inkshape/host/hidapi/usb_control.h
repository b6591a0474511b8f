#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "inkshape/util/expected.h"

namespace inkshape::host {

/// The control transfers hidapi 0.13 lacks, as a seam: reading string descriptors (UC-Logic
/// initialization) and the HID report descriptor of an interface.
class UsbControl {
 public:
  virtual ~UsbControl() = default;
  /// The raw string descriptor `index` (bLength, bDescriptorType 0x03, payload), language 0x0409.
  virtual Expected<std::vector<std::uint8_t>> string_descriptor(std::uint8_t index) = 0;
  /// The HID report descriptor of `interface` (GET_DESCRIPTOR, type 0x22).
  virtual Expected<std::vector<std::uint8_t>> report_descriptor(int interface) = 0;
};

/// Opens the first USB device with this VID:PID through libusb; a clear error when there is none
/// or it cannot be opened (permissions).
Expected<std::unique_ptr<UsbControl>> open_usb_control(std::uint16_t vendor_id, std::uint16_t product_id);

}  // namespace inkshape::host
