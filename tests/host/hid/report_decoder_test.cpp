#include "inkshape/host/hid/report_decoder.h"

#include <gtest/gtest.h>

#include "inkshape/device_proto/pen_report.h"
#include "inkshape/device_proto/report_descriptor.h"

namespace inkshape::host {
namespace {

PenLayout reference_layout() {
  auto d = parse_report_descriptor(device_proto::report_descriptor());
  EXPECT_TRUE(d);
  auto pen = discover_pen(*d);
  EXPECT_TRUE(pen);
  return *pen;
}

TEST(ExtractField, LittleEndianBitsAndSignExtension) {
  const std::uint8_t r[] = {0xAB, 0xCD, 0xEF, 0x80};
  EXPECT_EQ(extract_field(r, {0, 8, false, 0, 255}), 0xAB);
  EXPECT_EQ(extract_field(r, {4, 8, false, 0, 255}), 0xDA);
  EXPECT_EQ(extract_field(r, {8, 16, false, 0, 65535}), 0xEFCD);
  EXPECT_EQ(extract_field(r, {24, 8, true, -128, 127}), -128);
  EXPECT_EQ(extract_field(r, {1, 1, false, 0, 1}), 1);
  EXPECT_EQ(extract_field(r, {2, 1, false, 0, 1}), 0);
  EXPECT_EQ(extract_field(r, {0, 32, false, 0, 0xFFFFFFFF}), 0x80EFCDABll);
}

// Whatever device-proto encodes, the host decodes from the descriptor alone.
TEST(ReportDecoder, DecodesWhatTheFirmwareEncodes) {
  ReportDecoder dec(reference_layout());
  for (int i = 0; i < 500; ++i) {
    device_proto::PenReport in;
    in.x = static_cast<std::uint16_t>((i * 6151) % 32001);
    in.y = static_cast<std::uint16_t>((i * 977) % 20001);
    in.pressure = static_cast<std::uint16_t>((i * 131) % 8192);
    in.tilt_x = static_cast<std::int8_t>(i % 121 - 60);
    in.tilt_y = static_cast<std::int8_t>(60 - i % 121);
    in.tip = i & 1;
    in.barrel = i & 2;
    in.secondary_barrel = i & 4;
    in.invert = i & 8;
    in.eraser = i & 16;
    in.in_range = i & 32;
    std::uint8_t buf[device_proto::kPenReportSize];
    ASSERT_EQ(device_proto::encode_pen_report(in, buf), device_proto::Status::ok);
    auto out = dec.decode(buf);
    ASSERT_TRUE(out && *out);
    const DecodedPenReport& r = **out;
    EXPECT_EQ(r.x, in.x);
    EXPECT_EQ(r.y, in.y);
    EXPECT_EQ(r.pressure, in.pressure);
    EXPECT_EQ(r.tilt_x, in.tilt_x);
    EXPECT_EQ(r.tilt_y, in.tilt_y);
    EXPECT_EQ(r.tip, in.tip);
    EXPECT_EQ(r.barrel, in.barrel);
    EXPECT_EQ(r.secondary_barrel, in.secondary_barrel);
    EXPECT_EQ(r.invert, in.invert);
    EXPECT_EQ(r.eraser, in.eraser);
    EXPECT_EQ(r.in_range, in.in_range);
  }
}

TEST(ReportDecoder, ShortLongAndUnknownReports) {
  ReportDecoder dec(reference_layout());
  const std::uint8_t full[] = {1, 0x21, 0x10, 0x00, 0x20, 0x00, 0x30, 0x00, 0x05, 0xFB};
  auto shorter = dec.decode(std::span(full, 5));
  ASSERT_FALSE(shorter);
  EXPECT_NE(shorter.error().message.find("report 1 has 5 bytes"), std::string::npos);
  std::vector<std::uint8_t> longer(full, full + 10);
  longer.resize(16, 0xEE);
  auto l = dec.decode(longer);
  ASSERT_TRUE(l && *l);
  EXPECT_EQ((*l)->x, 0x10);
  const std::uint8_t other[] = {7, 1, 2, 3};
  auto o = dec.decode(other);
  ASSERT_TRUE(o);
  EXPECT_FALSE(*o);
  EXPECT_FALSE(dec.decode({}));
}

// 10moons sends every report twice; KYE declares a pen it never sends. The decoder follows the
// best-ranked layout that actually arrives and drops lower-ranked duplicates after it.
TEST(ReportDecoder, FollowsBestRankedReportThatArrives) {
  PenLayout layout;
  PenReportLayout hi, lo;
  hi.report_id = 5;
  lo.report_id = 1;
  hi.uses_report_id = lo.uses_report_id = true;
  hi.rank = 100;
  lo.rank = 40;
  hi.x = lo.x = FieldLocation{8, 8, false, 0, 255};
  hi.y = lo.y = FieldLocation{16, 8, false, 0, 255};
  layout.reports = {hi, lo};
  ReportDecoder dec(layout);
  const std::uint8_t a[] = {1, 10, 20}, b[] = {5, 10, 20};
  auto first = dec.decode(a);
  ASSERT_TRUE(first && *first);  // only the low-ranked one so far: it is the pen
  ASSERT_TRUE(*dec.decode(b));
  auto again = dec.decode(a);
  ASSERT_TRUE(again);
  EXPECT_FALSE(*again);  // now a duplicate
}

TEST(ReportDecoder, SkipFilterAndInvertedInRange) {
  PenLayout layout;
  PenReportLayout r;
  r.report_id = 8;
  r.uses_report_id = true;
  r.x = FieldLocation{16, 16, false, 0, 65535};
  r.y = FieldLocation{32, 16, false, 0, 65535};
  r.in_range = FieldLocation{15, 1, false, 0, 1};
  r.in_range_inverted = true;
  r.skip_if = {{1, 0xE0, 0xE0}};
  layout.reports = {r};
  ReportDecoder dec(layout);
  const std::uint8_t pad[] = {8, 0xE0, 0, 0, 0, 0};
  ASSERT_FALSE(*dec.decode(pad));
  const std::uint8_t pen[] = {8, 0x80, 1, 0, 2, 0};
  auto p = dec.decode(pen);
  ASSERT_TRUE(p && *p);
  EXPECT_FALSE((*p)->in_range);
}

}  // namespace
}  // namespace inkshape::host
