#include "inkshape/core/completion/contour_junctions.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// The corpus' own expectations: read from each sketch's "expect" (tees, cusps) where it says.
TEST(ContourJunctions, CorpusTeesAndCusps) {
  struct Case {
    const char* name;
    std::size_t tees, cusps, closed_chains;
  };
  for (const Case& c : {Case{"circle", 0, 0, 1}, Case{"cigar", 0, 0, 1}, Case{"torus", 0, 0, 2},
                        Case{"two_blobs", 0, 0, 2}, Case{"bean", 1, 1, 0}, Case{"open_segment", 0, 2, 0}}) {
    SCOPED_TRACE(c.name);
    const ContourJunctions j = find_junctions(sketch(c.name));
    EXPECT_EQ(j.tees(), c.tees);
    EXPECT_EQ(j.cusps(), c.cusps);
    std::size_t closed = 0;
    for (const auto& ch : j.chains) closed += ch.closed;
    EXPECT_EQ(closed, c.closed_chains);
  }
}

// The bean (seed Figure 3.3): its first point is the visible cusp, its last the tee, which ends on
// the stroke's own outline and is snapped onto it; the cusp's completion turns back, the tee's
// continues.
TEST(ContourJunctions, BeanTeeIsSnappedAndDirectionsFollowFigure311) {
  const Sketch sk = sketch("bean");
  const ContourJunctions j = find_junctions(sk);
  ASSERT_EQ(j.endpoints.size(), 2u);
  const ContourEndpoint& cusp = j.endpoints[0].kind == EndpointKind::cusp ? j.endpoints[0] : j.endpoints[1];
  const ContourEndpoint& tee = j.endpoints[0].kind == EndpointKind::tee ? j.endpoints[0] : j.endpoints[1];
  EXPECT_TRUE(cusp.at_start);
  EXPECT_FALSE(tee.at_start);
  EXPECT_EQ(tee.touched_chain, 0);
  const auto& first = sk.strokes[0].points.front();
  EXPECT_LT((cusp.position - Eigen::Vector2d(first.x, first.y)).norm(), 1e-9);
  // Cusp: opposite to the outward tangent, i.e. back along the stroke.
  const auto& pts = j.chains[0].points;
  EXPECT_GT(cusp.direction.dot(pts[1] - pts[0]), 0.0);
  // Tee: onward, out of the stroke's end.
  EXPECT_GT(tee.direction.dot(pts.back() - pts[pts.size() - 2]), 0.0);
}

// Figure 3.10: one contour drawn as two strokes that meet end to start, nearly collinear, is glued
// (no endpoints); a sharp corner between two strokes is not.
TEST(ContourJunctions, RegularEndpointsAreGlued) {
  Sketch two;
  Stroke a, b;
  // One circle in two strokes with an 8 px gap (along the contour) at one joint.
  for (int i = 0; i <= 40; ++i) {
    const double ta = M_PI * i / 40, tb = M_PI + 0.053 + (M_PI - 0.053) * i / 40;
    a.points.push_back({512 + 150 * std::cos(ta), 384 - 150 * std::sin(ta)});
    b.points.push_back({512 + 150 * std::cos(tb), 384 - 150 * std::sin(tb)});
  }
  two.strokes = {a, b};
  const ContourJunctions j = find_junctions(two);
  ASSERT_EQ(j.chains.size(), 1u);
  EXPECT_TRUE(j.chains[0].closed);
  EXPECT_TRUE(j.endpoints.empty());
  std::vector<int> glued = j.chains[0].strokes;
  std::sort(glued.begin(), glued.end());
  EXPECT_EQ(glued, (std::vector<int>{0, 1}));

  Sketch corner;
  corner.strokes = {line_stroke({{100, 100}, {300, 100}}), line_stroke({{310, 105}, {310, 300}})};
  const ContourJunctions k = find_junctions(corner);
  EXPECT_EQ(k.chains.size(), 2u);
  EXPECT_EQ(k.endpoints.size(), 4u);
}

TEST(ContourJunctions, ATeeOnAnotherStroke) {
  Sketch sk;
  sk.strokes = {line_stroke({{100, 300}, {500, 300}}), line_stroke({{300, 100}, {300, 295}})};
  const ContourJunctions j = find_junctions(sk);
  ASSERT_EQ(j.tees(), 1u);
  for (const auto& e : j.endpoints)
    if (e.kind == EndpointKind::tee) {
      EXPECT_EQ(e.touched_chain, 0);
      EXPECT_NEAR(e.position.y(), 300.0, 1e-9);  // snapped
      EXPECT_NEAR(e.direction.y(), 1.0, 1e-9);   // continues downward, behind the crossbar
    }
}

// A stem ending 7 px from the end of one stroke and 1 px from another: the tee snaps to the nearest
// point of the contours, measured from the stem's own end whichever stroke is looked at first.
TEST(ContourJunctions, TeeSnapsToTheNearestContour) {
  Sketch sk;
  sk.strokes = {line_stroke({{320, 200}, {305, 295}}), line_stroke({{100, 301}, {500, 301}}),
                line_stroke({{300, 100}, {300, 300}})};
  const ContourJunctions j = find_junctions(sk);
  int stems = 0;
  for (const auto& e : j.endpoints)
    if (j.chains[static_cast<std::size_t>(e.chain)].strokes == std::vector<int>{2} && !e.at_start) {
      ++stems;
      EXPECT_EQ(e.kind, EndpointKind::tee);
      EXPECT_EQ(e.touched_chain, 1);
      EXPECT_NEAR(e.position.x(), 300.0, 1e-9);
      EXPECT_NEAR(e.position.y(), 301.0, 1e-9);
    }
  EXPECT_EQ(stems, 1);
}

TEST(ContourJunctions, DegenerateStrokesAreRefused) {
  Sketch sk;
  sk.strokes = {line_stroke({{10, 10}, {10, 10}})};
  EXPECT_THROW(find_junctions(sk), InvalidInput);
}

}  // namespace
}  // namespace inkshape::core
