#include "inkshape/device_proto/pen_report.h"

#include "inkshape/device_proto/report_descriptor.h"

namespace inkshape::device_proto {
namespace {

// Byte offsets within the report; they follow the order of the Input items in the descriptor.
constexpr std::size_t kButtons = 1;
constexpr std::size_t kX = 2;
constexpr std::size_t kY = 4;
constexpr std::size_t kPressure = 6;
constexpr std::size_t kTiltX = 8;
constexpr std::size_t kTiltY = 9;
static_assert(kTiltY + 1 == kPenReportSize, "pen report layout and size disagree");

constexpr void put_le16(std::span<std::uint8_t> out, std::size_t at, std::uint16_t v) {
  out[at] = static_cast<std::uint8_t>(v & 0xFF);
  out[at + 1] = static_cast<std::uint8_t>(v >> 8);
}

constexpr std::uint16_t get_le16(std::span<const std::uint8_t> in, std::size_t at) {
  return static_cast<std::uint16_t>(in[at] | (in[at + 1] << 8));
}

}  // namespace

Status encode_pen_report(const PenReport& r, std::span<std::uint8_t> out) {
  if (out.size() < kPenReportSize) return Status::buffer_too_small;
  if (r.x > kLogicalMaxX || r.y > kLogicalMaxY || r.pressure > kPressureMax || r.tilt_x < -kTiltMaxDegrees ||
      r.tilt_x > kTiltMaxDegrees || r.tilt_y < -kTiltMaxDegrees || r.tilt_y > kTiltMaxDegrees) {
    return Status::value_out_of_range;
  }
  out[0] = kPenReportId;
  out[kButtons] =
      static_cast<std::uint8_t>((r.tip ? 0x01 : 0) | (r.barrel ? 0x02 : 0) | (r.secondary_barrel ? 0x04 : 0) |
                                (r.invert ? 0x08 : 0) | (r.eraser ? 0x10 : 0) | (r.in_range ? 0x20 : 0));
  put_le16(out, kX, r.x);
  put_le16(out, kY, r.y);
  put_le16(out, kPressure, r.pressure);
  out[kTiltX] = static_cast<std::uint8_t>(r.tilt_x);
  out[kTiltY] = static_cast<std::uint8_t>(r.tilt_y);
  return Status::ok;
}

Status decode_pen_report(std::span<const std::uint8_t> in, PenReport& out) {
  if (in.size() != kPenReportSize) return Status::wrong_length;
  if (in[0] != kPenReportId) return Status::wrong_report_id;
  const std::uint8_t b = in[kButtons];
  out.tip = b & 0x01;
  out.barrel = b & 0x02;
  out.secondary_barrel = b & 0x04;
  out.invert = b & 0x08;
  out.eraser = b & 0x10;
  out.in_range = b & 0x20;
  out.x = get_le16(in, kX);
  out.y = get_le16(in, kY);
  out.pressure = get_le16(in, kPressure);
  out.tilt_x = static_cast<std::int8_t>(in[kTiltX]);
  out.tilt_y = static_cast<std::int8_t>(in[kTiltY]);
  return Status::ok;
}

}  // namespace inkshape::device_proto
