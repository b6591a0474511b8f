#include "inkshape/device_proto/pen_script.h"

#include <cmath>

#include <gtest/gtest.h>

#include "inkshape/device_proto/report_descriptor.h"

namespace inkshape::device_proto {
namespace {

TEST(PenScript, InterpolatesEachSegmentAndHoldsTheLastState) {
  constexpr ScriptSegment s[] = {
      {10, 0, 0, 10, 20, 0, 0.2f, 0.6f, 0, 10, 0, 0, 4},
      {10, 10, 20, 10, 20, 5, 0, 0, 0, 0, 0, 0, 0, true},
  };
  EXPECT_EQ(script_duration_us(s), 20000u);
  const PenState mid = script_pen_at(s, 5000);
  EXPECT_FLOAT_EQ(mid.x_mm, 5);
  EXPECT_FLOAT_EQ(mid.y_mm, 10 + 4);  // the bump peaks half-way
  EXPECT_FLOAT_EQ(mid.pressure, 0.4f);
  EXPECT_FLOAT_EQ(mid.tilt_x_deg, 5);
  EXPECT_FLOAT_EQ(mid.height_mm, 0);
  const PenState after = script_pen_at(s, 10000);
  EXPECT_TRUE(after.barrel);
  EXPECT_FLOAT_EQ(after.height_mm, 5);
  EXPECT_TRUE(script_pen_at(s, 99999).barrel);
}

TEST(ScriptedPen, ScansOncePerPeriodUntilTheScriptEnds) {
  constexpr ScriptSegment s[] = {{10, 0, 0, 10, 0, 0, 0.5f, 0.5f}};
  ScriptedPen pen(s);
  pen.restart(1000);
  PenState p;
  int n = 0;
  while (pen.scan(p)) ++n;
  EXPECT_EQ(n, 10);
  pen.restart(2500);
  n = 0;
  while (pen.scan(p)) ++n;
  EXPECT_EQ(n, 4);
}

// The demonstration script stays on the tablet, moves continuously while in contact and
// touches with pressure the host takes for contact (over its 5 % threshold).
TEST(PenScript, TheDemoStaysOnTheTabletAndDrawsContinuously) {
  const auto script = demo_script();
  PenState last = script_pen_at(script, 0);
  int strokes = 0;
  bool contact_before = false;
  for (std::uint32_t t = 0; t < script_duration_us(script); t += 1000) {
    const PenState p = script_pen_at(script, t);
    EXPECT_GE(p.x_mm, 0);
    EXPECT_LE(p.x_mm, kLogicalMaxX / kUnitsPerMm);
    EXPECT_GE(p.y_mm, 0);
    EXPECT_LE(p.y_mm, kLogicalMaxY / kUnitsPerMm);
    const bool contact = p.height_mm <= 0;
    if (contact) {
      EXPECT_GE(p.pressure, 0.1f);
    }
    if (contact && contact_before) {
      EXPECT_LT(std::hypot(p.x_mm - last.x_mm, p.y_mm - last.y_mm), 1.0f);
    }
    if (contact && !contact_before) ++strokes;
    contact_before = contact;
    last = p;
  }
  EXPECT_EQ(strokes, 4);
}

}  // namespace
}  // namespace inkshape::device_proto
