#include "inkshape/core/completion/completability.h"

#include <cmath>

#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;
using Reason = UncompletableDrawing::Reason;

// A circle about (512, 384), counter-clockwise as the user sees it (surface inside).
Stroke outline(double r = 150) {
  Stroke s;
  for (int i = 0; i <= 96; ++i)
    s.points.push_back({512 + r * std::cos(2 * M_PI * i / 96), 384 - r * std::sin(2 * M_PI * i / 96)});
  return s;
}

// A stroke inside the outline spiralling out onto it at the top, arriving `degrees` from tangent:
// along r = 150 - k (pi/2 - theta) with k = 150 tan(degrees), counter-clockwise like the outline.
Stroke stem_onto_top(double degrees, double start_theta) {
  Stroke s;
  const double k = 150 * std::tan(degrees * M_PI / 180);
  for (int i = 0; i <= 40; ++i) {
    const double theta = start_theta + (M_PI / 2 - start_theta) * i / 40, r = 150 - k * (M_PI / 2 - theta);
    s.points.push_back({512 + r * std::cos(theta), 384 - r * std::sin(theta)});
  }
  return s;
}

std::optional<Reason> reason_of(const Sketch& sk) {
  try {
    check_completable(find_junctions(sk));
  } catch (const UncompletableDrawing& e) {
    return e.reason();
  }
  return std::nullopt;
}

TEST(Completability, ReasonsOfTheCorpus) {
  EXPECT_EQ(reason_of(sketch("bean")), std::nullopt);
  EXPECT_EQ(reason_of(sketch("torus")), std::nullopt);
  EXPECT_EQ(reason_of(sketch("open_segment")), Reason::open_segment);
  EXPECT_EQ(reason_of(sketch("clockwise_outline")), Reason::clockwise_outline);
}

// An arc between two cusps is an open segment outside every outline but a valid inner contour
// inside one (a torus seen nearly edge-on).
TEST(Completability, AnArcInsideAnOutlineIsNotAnOpenSegment) {
  Sketch inside;
  inside.strokes = {outline(), line_stroke({{452, 400}, {482, 410}, {512, 413}, {542, 410}, {572, 400}})};
  EXPECT_EQ(reason_of(inside), std::nullopt);
  Sketch outside;
  outside.strokes = {outline(), line_stroke({{752, 400}, {782, 410}, {812, 413}, {842, 410}, {872, 400}})};
  EXPECT_EQ(reason_of(outside), Reason::open_segment);
}

// A stem must reach the contour it ends on from its right (it is in front of the fold there); one
// arriving from the surface side is refused, unless it is so nearly tangent that the drawing
// cannot tell the side. The occluder is an inner contour (a body in front of a larger one), so the
// hidden continuation has sheets to lie on either way.
TEST(Completability, TeeStemsArriveFromTheOccludersRight) {
  Sketch steep;
  steep.strokes = {outline(300), outline(), stem_onto_top(30, M_PI / 2 - 0.5)};
  EXPECT_EQ(reason_of(steep), Reason::tee_from_surface_side);
  // On the outermost contour the same stem's continuation would leave every outline.
  Sketch outer;
  outer.strokes = {outline(), stem_onto_top(30, M_PI / 2 - 0.5)};
  EXPECT_EQ(reason_of(outer), Reason::tee_in_outer_region);
  Sketch grazing;
  grazing.strokes = {outline(300), outline(), stem_onto_top(5, M_PI / 6)};
  EXPECT_NE(reason_of(grazing), std::optional<Reason>(Reason::tee_from_surface_side));
}

}  // namespace
}  // namespace inkshape::core
