#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "inkshape/device_proto/firmware.h"
#include "inkshape/device_proto/pen_report.h"
#include "inkshape/device_proto/ports.h"
#include "inkshape/device_proto/status.h"

namespace inkshape::device_proto {

/// Report rates the tablet's timer can be set to (SET_FEATURE on the capabilities report).
inline constexpr std::uint16_t kMinReportRateHz = 50;
inline constexpr std::uint16_t kMaxReportRateHz = 1000;

/// The tablet application: what runs on the microcontroller whatever carries its reports. Each
/// timer tick turns the sensor's reading into at most one input report; the host configures it
/// through feature reports and starts or stops the stream (USB's SET_CONFIGURATION, or the
/// serial link's `start`). No heap, no virtual calls: the seams are the concepts of ports.h.
class TabletApp {
 public:
  explicit TabletApp(const FirmwareConfig& config = {});

  /// One report period, from the report-rate timer's interrupt: scans the sensor, samples it and
  /// sends the report while the host streams. Returns false when the sensor has ended.
  template <SensorFrontEnd Sensor, ReportPort Port>
  bool tick(Sensor& sensor, Port& port) {
    PenState pen;
    if (!sensor.scan(pen)) return false;
    std::uint8_t report[kPenReportSize];
    std::size_t n = 0;
    if (sample(pen, report, &n) == Status::ok && n > 0) {
      if (port.send_report({report, n}) != Status::ok) ++dropped_;
    }
    return true;
  }

  /// Samples the pen once; `*written` is 0 when nothing is to be sent (pen away, not streaming).
  Status sample(const PenState& pen, std::span<std::uint8_t> out, std::size_t* written);
  /// GET_FEATURE: the feature report `id` (report ID first) into `out`.
  Status get_feature(std::uint8_t id, std::span<std::uint8_t> out, std::size_t* written) const;
  /// SET_FEATURE: the capabilities report sets the report rate; its other fields must be as read.
  Status set_feature(std::span<const std::uint8_t> report);

  void set_streaming(bool on) { streaming_ = on; }
  bool streaming() const { return streaming_; }
  std::uint16_t report_rate_hz() const { return firmware_.capabilities().report_rate_hz; }
  std::uint32_t sample_period_us() const { return firmware_.sample_period_us(); }
  std::uint16_t firmware_version() const { return firmware_.capabilities().firmware_version; }
  /// True once after the host changed the rate: the board reprograms its timer.
  bool take_rate_change();
  /// Reports the port refused (its transmit buffer was full).
  std::uint32_t dropped_reports() const { return dropped_; }

 private:
  Firmware firmware_;
  bool streaming_ = false;
  bool rate_changed_ = false;
  std::uint32_t dropped_ = 0;
};

}  // namespace inkshape::device_proto
