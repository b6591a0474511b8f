#include "inkshape/host/daemon/kiosk_config.h"

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

std::string error_of(const std::string& text) {
  InkshapedOptions o;
  auto r = apply_kiosk_config(text, "k.conf", o);
  EXPECT_FALSE(r) << text;
  return r ? std::string() : r.error().message;
}

TEST(KioskConfig, EveryKeyIsApplied) {
  InkshapedOptions o;
  auto r = apply_kiosk_config(
      "canvas = 1920x1080\nactive-area = 0.1, 0.2, 0.9, 0.8\npressure-curve = 0.2, 0.1, 0.8, 0.9\n"
      "export = /tmp/k\nmode = contour  # trailing comment\npressure-depth = on\ngrab = off\nfullscreen = true\n"
      "idle-reset = 90\narchive-keep = 20\ncomplete-after = 1.5\nbarrel = complete\n",
      "k.conf", o);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(o.canvas, "1920x1080");
  ASSERT_TRUE(o.active_area);
  EXPECT_DOUBLE_EQ(o.active_area->width, 0.8);
  EXPECT_DOUBLE_EQ(o.active_area->height, 0.6000000000000001);
  EXPECT_EQ(o.pressure_curve.x1, 0.2);
  EXPECT_EQ(o.pressure_curve.y2, 0.9);
  EXPECT_EQ(o.export_dir, "/tmp/k");
  EXPECT_EQ(o.mode, "contour");
  EXPECT_TRUE(o.pressure_depth);
  EXPECT_FALSE(o.grab);
  EXPECT_EQ(o.idle_reset_s, 90);
  EXPECT_EQ(o.archive_keep, 20u);
  EXPECT_EQ(o.complete_after_s, 1.5);
  EXPECT_EQ(o.barrel, "complete");
}

TEST(KioskConfig, TheBundledConfigReads) {
  InkshapedOptions o;
  auto r = apply_kiosk_config_file(std::string(INKSHAPE_TEST_DATA) + "/../../data/kiosk.conf", o);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_GT(o.idle_reset_s, 0);
}

TEST(KioskConfig, ErrorsNameTheLineAndWhatIsWrong) {
  EXPECT_EQ(error_of("mode = blobs\ncolour = red\n"), "k.conf:2: unknown key \"colour\"");
  EXPECT_EQ(error_of("grab = maybe\n"), "k.conf:1: grab needs on or off (or true, false)");
  EXPECT_EQ(error_of("idle-reset = -1\n"), "k.conf:1: idle-reset needs a number >= 0, got \"-1\"");
  EXPECT_EQ(error_of("archive-keep = 2.5\n"), "k.conf:1: archive-keep needs a whole number");
  EXPECT_EQ(error_of("active-area = 0.5, 0.5, 0.1, 0.9\n"),
            "k.conf:1: active-area needs x0, y0, x1, y1 with x1 > x0, y1 > y0");
  EXPECT_EQ(error_of("pressure-curve = 0, 0, 2, 1\n"), "k.conf:1: pressure-curve control points lie in [0, 1]");
}

// "nan" reads as a number to sscanf, and every comparison with it is false: it must not pass the
// range checks as a number would.
TEST(KioskConfig, NotANumberIsNoNumber) {
  EXPECT_EQ(error_of("active-area = 0, 0, nan, 1\n"), "k.conf:1: active-area needs four numbers a, b, c, d");
  EXPECT_EQ(error_of("pressure-curve = nan, 0, 1, 1\n"), "k.conf:1: pressure-curve needs four numbers a, b, c, d");
  EXPECT_EQ(error_of("active-area = 0, 0, inf, 1\n"), "k.conf:1: active-area needs four numbers a, b, c, d");
  EXPECT_EQ(error_of("idle-reset = nan\n"), "k.conf:1: idle-reset needs a number >= 0, got \"nan\"");
}

TEST(KioskConfig, AMissingFileIsAnError) {
  InkshapedOptions o;
  auto r = apply_kiosk_config_file("/nonexistent/kiosk.conf", o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "cannot open config /nonexistent/kiosk.conf");
}

}  // namespace
}  // namespace inkshape::host
