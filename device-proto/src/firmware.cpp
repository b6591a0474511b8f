#include "inkshape/device_proto/firmware.h"

#include "inkshape/device_proto/report_descriptor.h"

namespace inkshape::device_proto {
namespace {

constexpr std::uint16_t quantize(float v, float scale, std::uint16_t max) {
  const float q = v * scale + 0.5f;
  if (!(q > 0)) return 0;  // also catches NaN
  if (q >= static_cast<float>(max)) return max;
  return static_cast<std::uint16_t>(q);
}

constexpr std::int8_t quantize_tilt(float deg) {
  if (!(deg == deg)) return 0;
  const float lim = static_cast<float>(kTiltMaxDegrees);
  const float c = deg < -lim ? -lim : (deg > lim ? lim : deg);
  return static_cast<std::int8_t>(c < 0 ? c - 0.5f : c + 0.5f);
}

}  // namespace

Firmware::Firmware(const FirmwareConfig& config)
    : config_(config), in_range_(config.debounce_samples), tip_(config.debounce_samples) {
  if (config_.report_rate_hz == 0) config_.report_rate_hz = 1;
}

std::uint32_t Firmware::sample_period_us() const { return 1000000u / config_.report_rate_hz; }

Capabilities Firmware::capabilities() const { return {kUnitsPerMm, config_.report_rate_hz, config_.firmware_version}; }

Status Firmware::sample(const PenState& pen, std::span<std::uint8_t> out, std::size_t* written) {
  *written = 0;
  if (out.size() < kPenReportSize) return Status::buffer_too_small;
  const bool in_range = in_range_.update(pen.height_mm <= config_.proximity_height_mm);
  const bool touching = tip_.update(in_range && pen.height_mm <= 0 && pen.pressure > 0);
  if (!in_range && !reported_in_range_) return Status::ok;

  PenReport r;
  r.in_range = in_range;
  r.x = quantize(pen.x_mm, kUnitsPerMm, kLogicalMaxX);
  r.y = quantize(pen.y_mm, kUnitsPerMm, kLogicalMaxY);
  if (in_range) {
    // The pressure sensor reads whatever force there is; the tip bit is the debounced switch.
    r.pressure = pen.height_mm <= 0 ? quantize(pen.pressure, kPressureMax, kPressureMax) : 0;
    r.invert = pen.eraser_end;
    r.tip = touching && !pen.eraser_end;
    r.eraser = touching && pen.eraser_end;
    r.barrel = pen.barrel;
    r.secondary_barrel = pen.secondary_barrel;
    r.tilt_x = quantize_tilt(pen.tilt_x_deg);
    r.tilt_y = quantize_tilt(pen.tilt_y_deg);
  }
  reported_in_range_ = in_range;
  const Status s = encode_pen_report(r, out);
  if (s == Status::ok) *written = kPenReportSize;
  return s;
}

}  // namespace inkshape::device_proto
