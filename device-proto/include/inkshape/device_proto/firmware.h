#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "inkshape/device_proto/capabilities_report.h"
#include "inkshape/device_proto/pen_report.h"
#include "inkshape/device_proto/status.h"

namespace inkshape::device_proto {

/// The physical pen as the sensor sees it at one instant.
struct PenState {
  float x_mm = 0;  // from the active area's top-left corner
  float y_mm = 0;
  float pressure = 0;  // force on the nib, 0..1 of full scale
  float tilt_x_deg = 0;
  float tilt_y_deg = 0;
  float height_mm = 100;  // nib above the surface; <= 0 is touching
  bool barrel = false;
  bool secondary_barrel = false;
  bool eraser_end = false;  // the pen is turned over
};

struct FirmwareConfig {
  std::uint16_t report_rate_hz = 200;
  float proximity_height_mm = 10;     // the coil reaches this far above the surface
  std::uint8_t debounce_samples = 2;  // a switch must read the same this many samples in a row
  std::uint16_t firmware_version = 0x0100;
};

/// A debounced binary input: changes state only after `samples` equal raw readings in a row.
class Debouncer {
 public:
  explicit constexpr Debouncer(std::uint8_t samples) : samples_(samples ? samples : 1) {}
  /// Feeds one raw reading and returns the debounced state.
  constexpr bool update(bool raw) {
    if (raw == state_) {
      run_ = 0;
    } else if (++run_ >= samples_) {
      state_ = raw;
      run_ = 0;
    }
    return state_;
  }
  constexpr bool state() const { return state_; }

 private:
  std::uint8_t samples_;
  std::uint8_t run_ = 0;
  bool state_ = false;
};

/// The tablet's sampling loop: called once per sample period with the pen state, it emits the
/// report a real firmware would (in-range and tip debounced, one out-of-range report when the pen
/// leaves, silence while it stays away).
class Firmware {
 public:
  explicit Firmware(const FirmwareConfig& config = {});

  /// Time between samples at the configured rate, in microseconds.
  std::uint32_t sample_period_us() const;

  /// Samples the pen once. On Status::ok, `*written` is the report length, or 0 when the pen is out
  /// of range and nothing is sent.
  Status sample(const PenState& pen, std::span<std::uint8_t> out, std::size_t* written);

  /// The capabilities feature report contents.
  Capabilities capabilities() const;

  /// Changes the report rate (the host's SET_FEATURE); 0 is taken as 1 Hz.
  void set_report_rate(std::uint16_t hz) { config_.report_rate_hz = hz ? hz : 1; }

 private:
  FirmwareConfig config_;
  Debouncer in_range_;
  Debouncer tip_;
  bool reported_in_range_ = false;
};

}  // namespace inkshape::device_proto
