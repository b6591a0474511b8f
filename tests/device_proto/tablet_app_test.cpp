#include "inkshape/device_proto/tablet_app.h"

#include <vector>

#include <gtest/gtest.h>

#include "inkshape/device_proto/capabilities_report.h"
#include "inkshape/device_proto/report_descriptor.h"

namespace inkshape::device_proto {
namespace {

struct OneReading {
  PenState pen;
  int left = 1;
  bool scan(PenState& out) {
    if (left-- <= 0) return false;
    out = pen;
    return true;
  }
};

struct Collect {
  std::vector<std::vector<std::uint8_t>> reports;
  bool full = false;
  Status send_report(std::span<const std::uint8_t> r) {
    if (full) return Status::buffer_too_small;
    reports.emplace_back(r.begin(), r.end());
    return Status::ok;
  }
};

static_assert(SensorFrontEnd<OneReading>);
static_assert(ReportPort<Collect>);

TEST(TabletApp, SendsNothingUntilTheHostStartsTheStream) {
  TabletApp app({1000, 10, 1, 0x0100});
  OneReading sensor{{.x_mm = 10, .height_mm = 2}, 3};
  Collect port;
  EXPECT_TRUE(app.tick(sensor, port));
  EXPECT_TRUE(port.reports.empty());
  app.set_streaming(true);
  EXPECT_TRUE(app.tick(sensor, port));
  ASSERT_EQ(port.reports.size(), 1u);
  PenReport r;
  ASSERT_EQ(decode_pen_report(port.reports[0], r), Status::ok);
  EXPECT_TRUE(r.in_range);
  EXPECT_EQ(r.x, 1600);
  port.full = true;
  EXPECT_TRUE(app.tick(sensor, port));
  EXPECT_EQ(app.dropped_reports(), 1u);
  EXPECT_FALSE(app.tick(sensor, port));  // the sensor has ended
}

TEST(TabletApp, CapabilitiesReadAndTheRateSet) {
  TabletApp app({200, 10, 2, 0x0102});
  std::uint8_t buf[kCapabilitiesReportSize];
  std::size_t n = 0;
  ASSERT_EQ(app.get_feature(kCapabilitiesReportId, buf, &n), Status::ok);
  ASSERT_EQ(n, kCapabilitiesReportSize);
  Capabilities c;
  ASSERT_EQ(decode_capabilities(buf, c), Status::ok);
  EXPECT_EQ(c, (Capabilities{kUnitsPerMm, 200, 0x0102}));
  EXPECT_EQ(app.get_feature(9, buf, &n), Status::wrong_report_id);

  c.report_rate_hz = 1000;
  (void)encode_capabilities(c, buf);
  ASSERT_EQ(app.set_feature(buf), Status::ok);
  EXPECT_EQ(app.report_rate_hz(), 1000);
  EXPECT_EQ(app.sample_period_us(), 1000u);
  EXPECT_TRUE(app.take_rate_change());
  EXPECT_FALSE(app.take_rate_change());

  for (std::uint16_t bad : {std::uint16_t{0}, std::uint16_t{49}, std::uint16_t{1001}}) {
    c.report_rate_hz = bad;
    (void)encode_capabilities(c, buf);
    EXPECT_EQ(app.set_feature(buf), Status::value_out_of_range) << bad;
  }
  c.report_rate_hz = 500;
  c.units_per_mm = 100;  // read-only fields must be as read
  (void)encode_capabilities(c, buf);
  EXPECT_EQ(app.set_feature(buf), Status::value_out_of_range);
  EXPECT_EQ(app.set_feature({buf, 3}), Status::wrong_length);
  EXPECT_EQ(app.report_rate_hz(), 1000);
}

}  // namespace
}  // namespace inkshape::device_proto
