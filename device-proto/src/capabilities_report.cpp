#include "inkshape/device_proto/capabilities_report.h"

#include "inkshape/device_proto/report_descriptor.h"

namespace inkshape::device_proto {

static_assert(kCapabilitiesReportSize == 1 + 3 * 2, "capabilities: id + three 16-bit fields");

Status encode_capabilities(const Capabilities& c, std::span<std::uint8_t> out) {
  if (out.size() < kCapabilitiesReportSize) return Status::buffer_too_small;
  out[0] = kCapabilitiesReportId;
  const std::uint16_t v[3] = {c.units_per_mm, c.report_rate_hz, c.firmware_version};
  for (std::size_t i = 0; i < 3; ++i) {
    out[1 + 2 * i] = static_cast<std::uint8_t>(v[i] & 0xFF);
    out[2 + 2 * i] = static_cast<std::uint8_t>(v[i] >> 8);
  }
  return Status::ok;
}

Status decode_capabilities(std::span<const std::uint8_t> in, Capabilities& out) {
  if (in.size() != kCapabilitiesReportSize) return Status::wrong_length;
  if (in[0] != kCapabilitiesReportId) return Status::wrong_report_id;
  auto le16 = [&](std::size_t at) { return static_cast<std::uint16_t>(in[at] | (in[at + 1] << 8)); };
  out.units_per_mm = le16(1);
  out.report_rate_hz = le16(3);
  out.firmware_version = le16(5);
  return Status::ok;
}

}  // namespace inkshape::device_proto
