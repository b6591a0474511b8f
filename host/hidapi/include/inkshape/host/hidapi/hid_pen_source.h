#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "inkshape/host/pen/pen_source.h"
#include "inkshape/host/pen/quirks.h"
#include "inkshape/util/expected.h"

struct hid_device_;  // hidapi's handle; hidapi.h stays inside hid_pen_source.cpp

namespace inkshape::host {

/// A HID node that carries a pen, as enumeration finds it.
struct HidDeviceEntry {
  std::string path;
  std::string name;
  std::uint16_t vendor_id = 0, product_id = 0;
  std::uint16_t usage_page = 0, usage = 0;
  int interface = -1;
};

/// Lists the connected HID nodes with a digitizer collection (usage page 0x0D, or Wacom's 0xFF0D
/// mirror of it). An empty list means no tablet; an error means enumeration itself failed.
Expected<std::vector<HidDeviceEntry>> enumerate_pen_devices();

struct HidOpenOptions {
  std::optional<std::string> path;         // /dev/hidrawN
  std::optional<std::uint16_t> vendor_id;  // with product_id: the first pen node of that device
  std::optional<std::uint16_t> product_id;
  int reopen_poll_ms = 500;  // how often to look for the device after it is lost
  /// Quirks consulted at open and reopen for vendor initialization (UclogicInit).
  std::vector<Quirk> quirks;
};

/// Reads a real tablet through hidapi. The report descriptor comes from sysfs or, failing that,
/// from the device through libusb. When the device goes away, read() says so once and then polls
/// enumeration until it is back, reopening it (same VID:PID and interface).
class HidPenSource final : public PenSource {
 public:
  static Expected<std::unique_ptr<HidPenSource>> open(const HidOpenOptions& options);
  ~HidPenSource() override;
  HidPenSource(const HidPenSource&) = delete;
  HidPenSource& operator=(const HidPenSource&) = delete;

  const std::vector<DeviceInfo>& devices() const override { return devices_; }
  ReadResult read(int timeout_ms) override;
  /// Why vendor initialization failed at the last (re)open, or empty: the tablet then stays in
  /// firmware mode and the quirk's ranges apply. For the caller's log.
  const std::string& init_warning() const { return init_warning_; }

 private:
  HidPenSource(hid_device_* handle, DeviceInfo info, HidOpenOptions options);
  bool try_reopen();

  hid_device_* handle_ = nullptr;
  std::vector<DeviceInfo> devices_;
  HidOpenOptions options_;
  std::string init_warning_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_poll_;
};

/// Reads a node's report descriptor from sysfs (/sys/class/hidraw/hidrawN/device/report_descriptor).
Expected<std::vector<std::uint8_t>> read_sysfs_report_descriptor(const std::string& hidraw_path);

}  // namespace inkshape::host
