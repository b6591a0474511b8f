#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace inkshape::host {

/// What a PenSource knows of its device.
struct DeviceInfo {
  std::string name;
  std::string path;       // hidraw path, or "trace:FILE#N"
  std::uint16_t bus = 3;  // linux/input.h BUS_*: 3 USB, 5 Bluetooth, 0x18 I2C
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  int interface = -1;
  std::vector<std::uint8_t> report_descriptor;
  /// The raw parameter string descriptor a UC-Logic tablet answered at vendor initialization
  /// (empty when it had none); resolve_device takes the real ranges from it.
  std::vector<std::uint8_t> vendor_params;
};

}  // namespace inkshape::host
