#include "inkshape/device_proto/firmware.h"

#include <gtest/gtest.h>

#include "inkshape/device_proto/report_descriptor.h"
#include "inkshape/host/hid/pen_layout.h"

namespace inkshape::device_proto {
namespace {

struct Out {
  Status status;
  std::size_t n;
  PenReport r;
};

Out sample(Firmware& fw, const PenState& pen) {
  std::uint8_t buf[kPenReportSize];
  Out o{};
  o.status = fw.sample(pen, buf, &o.n);
  if (o.n) {
    EXPECT_EQ(decode_pen_report(buf, o.r), Status::ok);
  }
  return o;
}

TEST(Firmware, SilentOutOfRangeThenDebouncedProximityAndTip) {
  Firmware fw({200, 10, 2, 0x0100});
  PenState away;
  EXPECT_EQ(sample(fw, away).n, 0u);
  PenState hover;
  hover.height_mm = 5;
  hover.x_mm = 100;
  EXPECT_EQ(sample(fw, hover).n, 0u);  // first reading: not yet debounced
  Out o = sample(fw, hover);
  ASSERT_EQ(o.n, kPenReportSize);
  EXPECT_TRUE(o.r.in_range);
  EXPECT_FALSE(o.r.tip);
  EXPECT_EQ(o.r.x, 16000);
  PenState down = hover;
  down.height_mm = 0;
  down.pressure = 0.5f;
  o = sample(fw, down);
  EXPECT_FALSE(o.r.tip);          // a single contact reading is a bounce
  EXPECT_EQ(o.r.pressure, 4096);  // the sensor still reads force
  o = sample(fw, down);
  EXPECT_TRUE(o.r.tip);
  o = sample(fw, hover);
  EXPECT_TRUE(o.r.tip);  // release debounced too
  EXPECT_EQ(o.r.pressure, 0);
  o = sample(fw, hover);
  EXPECT_FALSE(o.r.tip);
  sample(fw, away);
  o = sample(fw, away);
  ASSERT_EQ(o.n, kPenReportSize);  // one report saying the pen left
  EXPECT_FALSE(o.r.in_range);
  EXPECT_EQ(sample(fw, away).n, 0u);
}

TEST(Firmware, EraserEndAndButtonsAndClamping) {
  Firmware fw({200, 10, 1, 0x0100});
  PenState p;
  p.height_mm = 0;
  p.pressure = 2.0f;
  p.x_mm = -5;
  p.y_mm = 1e6f;
  p.tilt_x_deg = 90;
  p.tilt_y_deg = -90;
  p.eraser_end = true;
  p.barrel = true;
  Out o = sample(fw, p);
  ASSERT_EQ(o.status, Status::ok);
  EXPECT_TRUE(o.r.invert);
  EXPECT_TRUE(o.r.eraser);
  EXPECT_FALSE(o.r.tip);
  EXPECT_TRUE(o.r.barrel);
  EXPECT_EQ(o.r.x, 0);
  EXPECT_EQ(o.r.y, kLogicalMaxY);
  EXPECT_EQ(o.r.pressure, kPressureMax);
  EXPECT_EQ(o.r.tilt_x, 60);
  EXPECT_EQ(o.r.tilt_y, -60);
}

TEST(Firmware, RateAndCapabilities) {
  Firmware fw({250, 10, 2, 0x0203});
  EXPECT_EQ(fw.sample_period_us(), 4000u);
  const Capabilities c = fw.capabilities();
  EXPECT_EQ(c.units_per_mm, kUnitsPerMm);
  EXPECT_EQ(c.report_rate_hz, 250);
  std::uint8_t buf[kCapabilitiesReportSize];
  ASSERT_EQ(encode_capabilities(c, buf), Status::ok);
  Capabilities back;
  ASSERT_EQ(decode_capabilities(buf, back), Status::ok);
  EXPECT_EQ(back, c);
  EXPECT_EQ(encode_capabilities(c, std::span(buf, 3)), Status::buffer_too_small);
}

TEST(PenReport, EncodeDecodeAndErrors) {
  PenReport r;
  r.x = 123;
  r.y = 456;
  r.pressure = 789;
  r.tilt_x = -12;
  r.tip = r.in_range = true;
  std::uint8_t buf[kPenReportSize];
  ASSERT_EQ(encode_pen_report(r, buf), Status::ok);
  PenReport back;
  ASSERT_EQ(decode_pen_report(buf, back), Status::ok);
  EXPECT_EQ(back, r);
  EXPECT_EQ(encode_pen_report(r, std::span(buf, 4)), Status::buffer_too_small);
  r.x = kLogicalMaxX + 1;
  EXPECT_EQ(encode_pen_report(r, buf), Status::value_out_of_range);
  EXPECT_EQ(decode_pen_report(std::span(buf, 9), back), Status::wrong_length);
  buf[0] = 9;
  EXPECT_EQ(decode_pen_report(buf, back), Status::wrong_report_id);
}

// The descriptor read by the host's generic parser, an independent check of its bytes.
TEST(ReportDescriptor, HostParserSeesTheDeclaredPen) {
  auto d = host::parse_report_descriptor(report_descriptor());
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(d->find_report(host::ReportKind::input, kPenReportId)->wire_bytes(true), kPenReportSize);
  EXPECT_EQ(d->find_report(host::ReportKind::feature, kCapabilitiesReportId)->wire_bytes(true),
            kCapabilitiesReportSize);
  auto pen = host::discover_pen(*d);
  ASSERT_TRUE(pen);
  const host::PenReportLayout& r = pen->reports.at(0);
  EXPECT_EQ(pen->application, "Digitizers / Pen");
  EXPECT_EQ(r.x->logical_max, kLogicalMaxX);
  EXPECT_NEAR(*r.x->physical_max, 200.0, 1e-9);
  EXPECT_NEAR(*r.y->physical_max, 125.0, 1e-9);
  EXPECT_EQ(r.pressure->logical_max, kPressureMax);
  EXPECT_GE(r.pressure->bit_size, 12u);
  EXPECT_NEAR(*r.tilt_x->physical_min, -60.0, 1e-9);
  for (auto* f : {&r.tip, &r.barrel, &r.secondary_barrel, &r.invert, &r.eraser, &r.in_range})
    EXPECT_TRUE(f->has_value());
}

}  // namespace
}  // namespace inkshape::device_proto
