#include "inkshape/device_proto/tablet_app.h"

#include "inkshape/device_proto/capabilities_report.h"
#include "inkshape/device_proto/report_descriptor.h"

namespace inkshape::device_proto {

TabletApp::TabletApp(const FirmwareConfig& config) : firmware_(config) {}

Status TabletApp::sample(const PenState& pen, std::span<std::uint8_t> out, std::size_t* written) {
  const Status s = firmware_.sample(pen, out, written);
  if (!streaming_) *written = 0;  // the debouncers keep running; nothing goes out unconfigured
  return s;
}

Status TabletApp::get_feature(std::uint8_t id, std::span<std::uint8_t> out, std::size_t* written) const {
  *written = 0;
  if (id != kCapabilitiesReportId) return Status::wrong_report_id;
  const Status s = encode_capabilities(firmware_.capabilities(), out);
  if (s == Status::ok) *written = kCapabilitiesReportSize;
  return s;
}

Status TabletApp::set_feature(std::span<const std::uint8_t> report) {
  Capabilities wanted;
  const Status s = decode_capabilities(report, wanted);
  if (s != Status::ok) return s;
  const Capabilities now = firmware_.capabilities();
  if (wanted.units_per_mm != now.units_per_mm || wanted.firmware_version != now.firmware_version) {
    return Status::value_out_of_range;
  }
  if (wanted.report_rate_hz < kMinReportRateHz || wanted.report_rate_hz > kMaxReportRateHz) {
    return Status::value_out_of_range;
  }
  if (wanted.report_rate_hz != now.report_rate_hz) {
    firmware_.set_report_rate(wanted.report_rate_hz);
    rate_changed_ = true;
  }
  return Status::ok;
}

bool TabletApp::take_rate_change() {
  const bool changed = rate_changed_;
  rate_changed_ = false;
  return changed;
}

}  // namespace inkshape::device_proto
