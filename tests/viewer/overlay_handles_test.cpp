#include "inkshape/viewer/overlay_handles.h"

#include <gtest/gtest.h>

namespace inkshape::viewer {
namespace {

protocol::Overlay::Curve square(std::uint8_t label, float x, float y, float r = 4) {
  return {label, {{x - r, y - r}, {x + r, y - r}, {x + r, y + r}, {x - r, y + r}, {x - r, y - r}}};
}

TEST(OverlayHandles, APressTakesTheNearestHandleWithinTheRadius) {
  protocol::Overlay ov;
  ov.curves = {square(0, 100, 100), square(3, 200, 200), square(4, 300, 300), square(4, 310, 300)};
  EXPECT_EQ(handle_at(ov, {303, 301}, 6), Eigen::Vector2d(300, 300));
  EXPECT_EQ(handle_at(ov, {308, 299}, 6), Eigen::Vector2d(310, 300));
  EXPECT_FALSE(handle_at(ov, {330, 300}, 6).has_value());   // too far
  EXPECT_FALSE(handle_at(ov, {100, 100}, 50).has_value());  // a drawn contour is not a handle
  EXPECT_FALSE(handle_at(ov, {200, 200}, 6).has_value());   // nor a hidden cusp's marker
  EXPECT_FALSE(handle_at(protocol::Overlay{}, {0, 0}, 6).has_value());
}

}  // namespace
}  // namespace inkshape::viewer
