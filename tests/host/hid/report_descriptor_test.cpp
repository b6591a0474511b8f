#include "inkshape/host/hid/report_descriptor.h"

#include <set>

#include <gtest/gtest.h>

#include "test_data.h"

namespace inkshape::host {
namespace {

TEST(ReportDescriptor, EveryRealDescriptorParses) {
  const auto files = test::files_in("hid/rdesc", ".hex");
  ASSERT_EQ(files.size(), 37u);
  for (const std::string& f : files) {
    const auto bytes = test::descriptor(f);
    auto d = parse_report_descriptor(bytes);
    ASSERT_TRUE(d) << f << ": " << d.error().message;
    EXPECT_FALSE(d->reports.empty()) << f;
    EXPECT_FALSE(d->collections.empty()) << f;
  }
}

// Huion HS610 interface 1, checked by hand against HID 1.11 §6.2.2:
//   85 0A           Report ID 10
//   09 42 09 44 09 45 09 3C / 75 01 95 06 81 02   six 1-bit inputs: Tip, Barrel, Eraser, Invert
//                                                 (the last usage repeats for elements 4 and 5)
//   09 32 75 01 95 01 81 02                       In Range at payload bit 6
//   81 03                                         one constant bit
//   05 01 09 30 09 31 55 0D 65 33 26 FF 7F 35 00 46 00 08 75 10 95 02 81 02
//                                                 X, Y: 16 bits at payload bits 8 and 24,
//                                                 logical 0..32767, physical 0..2048, unit 0x33, exp -3
//   05 0D 09 30 26 FF 1F 75 10 95 01 81 02        Tip Pressure 0..8191 at payload bit 40
//   09 3D 09 3E 15 81 25 7F 75 08 95 02 81 02     X/Y Tilt -127..127 at payload bits 56, 64
TEST(ReportDescriptor, HuionHs610FieldsByHand) {
  auto d = parse_report_descriptor(test::descriptor("digimend_huion_hs610_if1_pen.hex"));
  ASSERT_TRUE(d);
  EXPECT_TRUE(d->uses_report_ids);
  const ReportInfo* r = d->find_report(ReportKind::input, 10);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->wire_bytes(true), 10u);
  auto find = [&](Usage u) -> const ReportField* {
    for (const ReportField& f : d->fields)
      for (std::size_t i = 0; i < f.count; ++i)
        if (f.usage_at(i) == u) return &f;
    return nullptr;
  };
  const ReportField* x = find(make_usage(0x01, 0x30));
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(x->bit_offset, 8u);
  EXPECT_EQ(x->bit_size, 16u);
  EXPECT_EQ(x->count, 2u);
  EXPECT_EQ(x->logical_max, 32767);
  EXPECT_EQ(x->physical_max, 2048);
  EXPECT_EQ(x->unit, 0x33u);
  EXPECT_EQ(x->unit_exponent, -3);
  const ReportField* p = find(make_usage(0x0D, 0x30));
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->bit_offset, 40u);
  EXPECT_EQ(p->logical_max, 8191);
  const ReportField* tilt = find(make_usage(0x0D, 0x3D));
  ASSERT_NE(tilt, nullptr);
  EXPECT_EQ(tilt->logical_min, -127);
  EXPECT_EQ(tilt->logical_max, 127);
  EXPECT_EQ(tilt->bit_offset, 56u);
}

// "15 00 25 FF": Logical Maximum 0xFF in one byte is -1 when read signed; with a minimum of 0
// it means 255 (Linux hid-core reads it unsigned; the KYE M406 and 10moons descriptors need it).
TEST(ReportDescriptor, OneByteLogicalMaximumFF) {
  const std::vector<std::uint8_t> b = {0x05, 0x01, 0x09, 0x02, 0xA1, 0x01, 0x09, 0x30, 0x15, 0x00,
                                       0x25, 0xFF, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02, 0xC0};
  auto d = parse_report_descriptor(b);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->fields[0].logical_min, 0);
  EXPECT_EQ(d->fields[0].logical_max, 255);
}

TEST(ReportDescriptor, NegativeMinimumKeepsSignedMaximum) {
  const std::vector<std::uint8_t> b = {0x05, 0x0D, 0x09, 0x02, 0xA1, 0x01, 0x09, 0x3D, 0x15, 0x81,
                                       0x25, 0x7F, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02, 0xC0};
  auto d = parse_report_descriptor(b);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->fields[0].logical_min, -127);
  EXPECT_EQ(d->fields[0].logical_max, 127);
}

// Push; Usage Page (GD); X; Pop; Usage 0x30 is Tip Pressure only if Pop restores the page.
TEST(ReportDescriptor, PopRestoresUsagePage) {
  const std::vector<std::uint8_t> b = {0x05, 0x0D, 0x09, 0x02, 0xA1, 0x01, 0xA4, 0x05, 0x01, 0x09, 0x30, 0x75,
                                       0x10, 0x95, 0x01, 0x81, 0x02, 0xB4, 0x09, 0x30, 0x81, 0x02, 0xC0};
  auto d = parse_report_descriptor(b);
  ASSERT_TRUE(d);
  ASSERT_EQ(d->fields.size(), 2u);
  EXPECT_EQ(d->fields[0].usage_at(0), make_usage(0x01, 0x30));
  EXPECT_EQ(d->fields[1].usage_at(0), make_usage(0x0D, 0x30));
  EXPECT_EQ(d->fields[1].bit_offset, 16u);
}

TEST(ReportDescriptor, ExtendedUsageCarriesItsPage) {
  const std::vector<std::uint8_t> b = {0x05, 0x0D, 0x09, 0x02, 0xA1, 0x01, 0x0B, 0x30, 0x00,
                                       0x01, 0x00, 0x75, 0x10, 0x95, 0x01, 0x81, 0x02, 0xC0};
  auto d = parse_report_descriptor(b);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->fields[0].usage_at(0), make_usage(0x01, 0x30));
}

TEST(ReportDescriptor, UsageRangeAndLongItemAndZeroLengthItems) {
  const std::vector<std::uint8_t> b = {0x05, 0x09, 0x09, 0x01, 0xA1, 0x01, 0xFE, 0x02, 0x10,
                                       0xAA, 0xBB, 0x19, 0x01, 0x29, 0x03, 0x14, 0x25, 0x01,
                                       0x75, 0x01, 0x95, 0x03, 0x81, 0x02, 0xA0, 0xC0, 0xC0};
  auto d = parse_report_descriptor(b);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(d->long_items_skipped, 1u);
  ASSERT_EQ(d->fields.size(), 1u);
  EXPECT_EQ(d->fields[0].usages.size(), 3u);
  EXPECT_EQ(d->fields[0].usage_at(2), make_usage(0x09, 0x03));
  EXPECT_EQ(d->collections.size(), 2u);
}

TEST(ReportDescriptor, ReportsPerIdAreSizedSeparately) {
  auto d = parse_report_descriptor(test::descriptor("whd_wacom_intuos_pro_m_gen3_056a_03f7.hex"));
  ASSERT_TRUE(d);
  std::set<int> ids;
  for (const ReportInfo& r : d->reports) ids.insert(r.report_id);
  EXPECT_EQ(ids.size(), 55u);
  const ReportInfo* r6 = d->find_report(ReportKind::input, 6);
  ASSERT_NE(r6, nullptr);
  EXPECT_EQ(r6->wire_bytes(true), 18u);  // MANIFEST: (6, 18)
}

struct BadCase {
  std::vector<std::uint8_t> bytes;
  std::string message;
};

TEST(ReportDescriptor, BadDescriptorsSayWhatAndWhere) {
  const std::vector<BadCase> cases = {
      {{}, "empty"},
      {{0x05, 0x0D, 0x26, 0xFF}, "at byte 2"},  // truncated data
      {{0x05, 0x0D, 0xC0}, "End Collection without an open collection at byte 2"},
      {{0x05, 0x0D, 0xB4}, "Pop without Push at byte 2"},
      {{0x85, 0x00}, "Report ID 0 is invalid"},
      {{0x09, 0x02, 0xA1, 0x01, 0x75, 0x08}, "never closed"},
      {{0xFE, 0x05, 0x00, 0x01}, "long item data runs past the end at byte 0"},
      {{0x29, 0x03}, "Usage Maximum without Usage Minimum at byte 0"},
      {{0x0C}, "reserved"},  // main item tag 0 is not defined
      {{0xFC}, "reserved item type"},
      {{0x77, 0x00, 0x10, 0x00, 0x00, 0x81, 0x02}, "Report Size"},
  };
  for (const BadCase& c : cases) {
    auto d = parse_report_descriptor(c.bytes);
    ASSERT_FALSE(d) << c.message;
    EXPECT_NE(d.error().message.find(c.message), std::string::npos) << d.error().message;
  }
}

// An independent item walker finds where the first top-level collection closes; every shorter
// prefix leaves an item cut or a collection open and must be an error, never a crash.
TEST(ReportDescriptor, EveryTruncationOfARealDescriptorIsAnErrorNotACrash) {
  const auto bytes = test::descriptor("whd_wacom_one_pen_display_056a_03a6.hex");
  std::size_t pos = 0, first_end = 0;
  int depth = 0;
  while (pos < bytes.size() && first_end == 0) {
    const std::uint8_t p = bytes[pos];
    if (p == 0xA1) ++depth;
    if (p == 0xC0 && --depth == 0) first_end = pos + 1;
    pos += 1 + ((p & 3) == 3 ? 4 : (p & 3));
  }
  ASSERT_GT(first_end, 20u);
  for (std::size_t n = 1; n < bytes.size(); ++n) {
    auto d = parse_report_descriptor(std::span(bytes.data(), n));
    if (n < first_end) {
      EXPECT_FALSE(d) << "prefix of " << n << " bytes parsed";
    }
  }
}

TEST(HexBytes, ParsesSeveralSpellings) {
  auto a = parse_hex_bytes("# header\n05 0d 09 02\n0xA1, 0x01 # tail\n");
  ASSERT_TRUE(a);
  EXPECT_EQ(*a, (std::vector<std::uint8_t>{0x05, 0x0d, 0x09, 0x02, 0xa1, 0x01}));
  EXPECT_FALSE(parse_hex_bytes("05 0g"));
  EXPECT_FALSE(parse_hex_bytes("050"));
}

}  // namespace
}  // namespace inkshape::host
