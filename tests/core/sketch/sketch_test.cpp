#include "inkshape/core/sketch/sketch.h"

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

TEST(Sketch, ModeNamesRoundTrip) {
  for (Mode m : {Mode::contour, Mode::blobs, Mode::curves}) EXPECT_EQ(parse_mode(mode_name(m)), m);
  EXPECT_EQ(mode_name(Mode::blobs), "blobs");
  EXPECT_FALSE(parse_mode("Blobs").has_value());
  EXPECT_FALSE(parse_mode("").has_value());
}

TEST(Sketch, DefaultsAreTheDesignsCanvasAndContourMode) {
  const Sketch s;
  EXPECT_EQ(s.canvas, (Canvas{1024, 768}));
  EXPECT_EQ(s.mode, Mode::contour);
}

}  // namespace
}  // namespace inkshape::core
