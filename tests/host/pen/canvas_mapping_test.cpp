#include "inkshape/host/pen/canvas_mapping.h"

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

TEST(CanvasMapping, InverseOfItself) {
  const CanvasMapping m({10, 20, 200, 125}, {1024, 768});
  for (double x : {0.0, 100.5, 1024.0})
    for (double y : {0.0, 383.25, 768.0}) {
      double tx, ty, px, py;
      m.to_tablet(x, y, tx, ty);
      m.to_canvas(tx, ty, px, py);
      EXPECT_NEAR(px, x, 1e-9);
      EXPECT_NEAR(py, y, 1e-9);
      EXPECT_GE(tx, 10 - 1e-9);
      EXPECT_LE(tx, 210 + 1e-9);
      EXPECT_GE(ty, 20 - 1e-9);
      EXPECT_LE(ty, 145 + 1e-9);
    }
}

// "Force proportions": a wide area on a 4:3 canvas uses its full height and the centred part of
// its width, so a circle on the tablet stays a circle on the canvas.
TEST(CanvasMapping, TheAspectIsKeptAndTheAreaCentred) {
  const CanvasMapping m({0, 0, 200, 100}, {800, 600});
  EXPECT_NEAR(m.scale(), 100.0 / 600, 1e-12);
  double px, py;
  m.to_canvas(100, 50, px, py);  // the area's centre is the canvas's
  EXPECT_NEAR(px, 400, 1e-9);
  EXPECT_NEAR(py, 300, 1e-9);
  double x0, y0, x1, y1;
  m.to_canvas(100 - 10, 50, x0, y0);
  m.to_canvas(100, 50 - 10, x1, y1);
  EXPECT_NEAR(400 - x0, 300 - y1, 1e-9);  // 10 units left and 10 up are the same distance
}

TEST(CanvasMapping, AnEmptyAreaIsTheCanvasItself) {
  const CanvasMapping m({0, 0, 0, 0}, {640, 480});
  double px, py;
  m.to_canvas(320, 240, px, py);
  EXPECT_NEAR(px, 320, 1e-9);
  EXPECT_NEAR(py, 240, 1e-9);
}

}  // namespace
}  // namespace inkshape::host
