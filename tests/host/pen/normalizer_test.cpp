#include "inkshape/host/pen/normalizer.h"

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

PenLayout layout_with(bool tip, bool pressure) {
  PenReportLayout r;
  r.x = FieldLocation{0, 16, false, 0, 1000, 0.0, 200.0};
  r.y = FieldLocation{16, 16, false, 0, 1000, 0.0, 100.0};
  if (pressure) r.pressure = FieldLocation{32, 16, false, 0, 1000};
  if (tip) r.tip = FieldLocation{48, 1, false, 0, 1};
  r.in_range = FieldLocation{49, 1, false, 0, 1};
  r.tilt_x = FieldLocation{56, 8, true, -60, 60, -60.0, 60.0};
  PenLayout l;
  l.reports = {r};
  return l;
}

DecodedPenReport at(std::int64_t x, std::int64_t y, std::int64_t p, bool tip, bool in_range = true) {
  DecodedPenReport r;
  r.x = x;
  r.y = y;
  r.pressure = p;
  r.tip = tip;
  r.in_range = in_range;
  return r;
}

// 200 x 100 mm onto 1000 x 1000 px: the used area is the centred 100 x 100 mm square.
TEST(Normalizer, KeepsAspectRatio) {
  NormalizerConfig c;
  c.canvas = {1000, 1000};
  Normalizer n(layout_with(true, true), c);
  const PenSample centre = n.normalize(at(500, 500, 0, false), 0);
  EXPECT_NEAR(centre.x, 500, 1e-9);
  EXPECT_NEAR(centre.y, 500, 1e-9);
  const PenSample left = n.normalize(at(250, 0, 0, false), 0);  // 50 mm: the left edge of the square
  EXPECT_NEAR(left.x, 0, 1e-9);
  const PenSample outside = n.normalize(at(0, 1000, 0, false), 0);
  EXPECT_EQ(outside.x, 0);
  EXPECT_EQ(outside.y, 1000);
  // a 10 mm step is the same number of pixels both ways
  const PenSample a = n.normalize(at(500, 500, 0, false), 0), b = n.normalize(at(550, 600, 0, false), 0);
  EXPECT_NEAR(b.x - a.x, b.y - a.y, 1e-9);
}

TEST(Normalizer, ContactHysteresis) {
  NormalizerConfig c;
  Normalizer n(layout_with(true, true), c);
  EXPECT_FALSE(n.normalize(at(1, 1, 0, false), 0).contact);
  EXPECT_FALSE(n.normalize(at(1, 1, 30, true), 0.01).contact);    // 3 %: resting pen
  EXPECT_TRUE(n.normalize(at(1, 1, 60, true), 0.02).contact);     // 6 %: down
  EXPECT_TRUE(n.normalize(at(1, 1, 20, true), 0.03).contact);     // 2 %: a light stroke holds
  EXPECT_FALSE(n.normalize(at(1, 1, 10, true), 0.04).contact);    // 1 %: up
  EXPECT_FALSE(n.normalize(at(1, 1, 500, false), 0.05).contact);  // tip switch off
}

TEST(Normalizer, PressureIsExactWithLinearCurve) {
  Normalizer n(layout_with(true, true), {});
  n.normalize(at(1, 1, 0, false), 0);
  for (int p = 60; p <= 1000; p += 7) {
    const PenSample s = n.normalize(at(1, 1, p, true), 0.1);
    ASSERT_TRUE(s.contact);
    EXPECT_NEAR(s.pressure, p / 1000.0, 1e-12);
  }
}

// A worn nib reports pressure while hovering; after proximity-in that pre-load is the offset.
TEST(Normalizer, DetectsPressureOffsetWhileHovering) {
  Normalizer n(layout_with(true, true), {});
  n.normalize(at(1, 1, 0, false, false), 0);
  n.normalize(at(1, 1, 40, false), 0.01);
  n.normalize(at(1, 1, 30, false), 0.02);
  EXPECT_EQ(n.pressure_offset(), 30);
  const PenSample s = n.normalize(at(1, 1, 30 + 485, true), 0.03);
  EXPECT_TRUE(s.contact);
  EXPECT_NEAR(s.pressure, 0.5, 1e-12);
}

TEST(Normalizer, OffsetAboveHalfTheRangeIsRejected) {
  Normalizer n(layout_with(true, true), {});
  n.normalize(at(1, 1, 700, false), 0);
  EXPECT_EQ(n.pressure_offset(), 0);
}

TEST(Normalizer, TimeIsMonotonic) {
  Normalizer n(layout_with(true, true), {});
  EXPECT_EQ(n.normalize(at(1, 1, 0, false), 2.0).t, 2.0);
  EXPECT_EQ(n.normalize(at(1, 1, 0, false), 1.0).t, 2.0);
  EXPECT_EQ(n.normalize(at(1, 1, 0, false), 3.0).t, 3.0);
}

TEST(Normalizer, EraserIsADistinctTool) {
  Normalizer n(layout_with(true, true), {});
  DecodedPenReport r = at(1, 1, 0, false);
  r.invert = true;
  EXPECT_EQ(n.normalize(r, 0).tool, core::Tool::eraser);
  r.invert = false;
  EXPECT_EQ(n.normalize(r, 0).tool, core::Tool::pen);
}

TEST(Normalizer, WithoutPressureTheTipSwitchDecides) {
  Normalizer n(layout_with(true, false), {});
  EXPECT_TRUE(n.normalize(at(1, 1, 0, true), 0).contact);
  EXPECT_FALSE(n.normalize(at(1, 1, 0, false), 0).contact);
}

TEST(Normalizer, AxisSwapAndInvert) {
  NormalizerConfig c;
  c.canvas = {1000, 500};
  c.invert_x = true;
  Normalizer n(layout_with(true, true), c);
  EXPECT_NEAR(n.normalize(at(0, 0, 0, false), 0).x, 1000, 1e-9);
}

}  // namespace
}  // namespace inkshape::host
