#include "quirk_values.h"

#include <gtest/gtest.h>

namespace inkshape::host::detail {
namespace {

TEST(QuirkValues, Numbers) {
  EXPECT_EQ(parse_quirk_int(" 42 "), 42);
  EXPECT_EQ(parse_quirk_int("0x1F"), 31);
  EXPECT_EQ(parse_quirk_int("-7"), -7);
  EXPECT_FALSE(parse_quirk_int("12a"));
  EXPECT_FALSE(parse_quirk_int(""));
  EXPECT_DOUBLE_EQ(*parse_quirk_double("2.5"), 2.5);
  EXPECT_FALSE(parse_quirk_double("2.5mm"));
  EXPECT_EQ(split("a:b::c", ':').size(), 4u);
}

TEST(QuirkValues, FieldsAsBitsOrRanges) {
  const auto tip = parse_field("1.0");
  ASSERT_TRUE(tip);
  EXPECT_EQ(tip->bit_offset, 8u);
  EXPECT_EQ(tip->bit_size, 1u);
  const auto x = parse_field("2:16:0:50800");
  ASSERT_TRUE(x);
  EXPECT_EQ(x->bit_offset, 16u);
  EXPECT_EQ(x->logical_max, 50800);
  const auto tilt = parse_field("10:8s");
  ASSERT_TRUE(tilt);
  EXPECT_TRUE(tilt->is_signed);
  EXPECT_EQ(tilt->logical_min, -128);
  EXPECT_EQ(tilt->logical_max, 127);
  EXPECT_FALSE(parse_field("1.9"));
  EXPECT_FALSE(parse_field("2:40"));
  EXPECT_FALSE(parse_field("2:16:9:3"));
}

TEST(QuirkValues, LayoutsNeedAnIdAndXY) {
  const auto l = parse_layout("id=8 bytes=12 in_range=1.7 tip=1.0 x=2:16:0:50800 y=4:16:0:31750 skip_if=1:0xF0:0xE0");
  ASSERT_TRUE(l) << l.error().message;
  EXPECT_EQ(l->report_id, 8);
  EXPECT_TRUE(l->uses_report_id);
  EXPECT_EQ(l->report_bytes, 12u);
  ASSERT_TRUE(l->in_range);
  EXPECT_EQ(l->in_range->bit_offset, 15u);
  ASSERT_EQ(l->skip_if.size(), 1u);
  EXPECT_NE(parse_layout("x=2:16 y=4:16").error().message.find("needs id"), std::string::npos);
  EXPECT_NE(parse_layout("id=1 x=2:16").error().message.find("needs x and y"), std::string::npos);
  EXPECT_NE(parse_layout("id=1 wheel=3:8 x=2:16 y=4:16").error().message.find("unknown layout key \"wheel\""),
            std::string::npos);
  EXPECT_NE(parse_layout("id=1 x=2:99 y=4:16").error().message.find("x: bad byte offset"), std::string::npos);
}

}  // namespace
}  // namespace inkshape::host::detail
