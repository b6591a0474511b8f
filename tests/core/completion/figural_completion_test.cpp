#include "inkshape/core/completion/figural_completion.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "inkshape/core/completion/huffman_validator.h"
#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"
#include "contour_drawings.h"
#include "hand_drawn.h"
#include "visible_contours.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;
using namespace test_oracle;

std::size_t hidden_cusps(const CompletionConfiguration& c) {
  std::size_t n = 0;
  for (const auto& h : c.hidden) n += h.hidden_cusp.has_value();
  return n;
}

// The corpus: four drawings need no completion; the bean gets one hidden cusp, a label-1 curve from
// the visible cusp to it and a label-2 curve from it to the tee (seed Figure 3.17).
TEST(FiguralCompletion, CorpusWithoutJunctionsNeedsNoHiddenContours) {
  for (const char* name : {"circle", "cigar", "torus", "two_blobs"}) {
    SCOPED_TRACE(name);
    const FiguralCompletion f = complete_figure(sketch(name));
    ASSERT_FALSE(f.configurations.empty());
    EXPECT_TRUE(f.configurations[0].hidden.empty());
    EXPECT_TRUE(huffman_violations(f.configurations[0].drawing).empty());
  }
}

TEST(FiguralCompletion, BeanGetsOneHiddenCuspBetweenLabelOneAndLabelTwo) {
  const FiguralCompletion f = complete_figure(sketch("bean"));
  ASSERT_FALSE(f.configurations.empty());
  const CompletionConfiguration& best = f.configurations[0];
  ASSERT_EQ(best.hidden.size(), 1u);
  const HiddenContour& h = best.hidden[0];
  ASSERT_TRUE(h.hidden_cusp.has_value());
  ASSERT_EQ(h.pieces.size(), 2u);
  // The bean's stroke starts at the visible cusp and ends at the tee: the hidden contour runs from
  // the tee (label 2) to the hidden cusp and on to the visible cusp (label 1).
  const ContourEndpoint& from = f.junctions.endpoints[static_cast<std::size_t>(h.from)];
  const ContourEndpoint& to = f.junctions.endpoints[static_cast<std::size_t>(h.to)];
  EXPECT_EQ(from.kind, EndpointKind::tee);
  EXPECT_EQ(to.kind, EndpointKind::cusp);
  EXPECT_EQ(h.labels, (std::vector<int>{2, 1}));
  EXPECT_EQ(hidden_cusps(best), 1u);
  EXPECT_TRUE(huffman_violations(best.drawing).empty());
  // The hidden cusp lies inside the bean's outline (it is hidden behind the body, §3.4.5).
  EXPECT_GE(sheets_at(best.drawing, h.hidden_cusp->position + Eigen::Vector2d(2, 2)), 2);
}

TEST(FiguralCompletion, ImpossibleDrawingsAreRejectedWithTheirReason) {
  auto reason_of = [](const Sketch& s) {
    try {
      (void)complete_figure(s);
    } catch (const UncompletableDrawing& e) {
      return e.reason();
    }
    ADD_FAILURE() << "completed";
    return UncompletableDrawing::Reason::no_valid_pairing;
  };
  EXPECT_EQ(reason_of(sketch("open_segment")), UncompletableDrawing::Reason::open_segment);
  EXPECT_EQ(reason_of(sketch("clockwise_outline")), UncompletableDrawing::Reason::clockwise_outline);
  // A cusp in the outer region: a stroke that ends outside a circle after touching it from outside
  // would be a tee whose hidden part is behind the circle, but its free end is a cusp outside.
  Sketch cusp_out;
  cusp_out.strokes = {circle_stroke(512, 384, 150, 96), line_stroke({{700, 384}, {680, 384}, {662, 384}})};
  cusp_out.strokes[0].points.back() = cusp_out.strokes[0].points.front();
  // The circle must run counter-clockwise on screen: reverse the points of circle_stroke (y down).
  std::reverse(cusp_out.strokes[0].points.begin(), cusp_out.strokes[0].points.end());
  EXPECT_EQ(reason_of(cusp_out), UncompletableDrawing::Reason::cusp_in_outer_region);
  // A bean drawn with its cusp 10 px from the body reads as two tees, and no hidden contour between
  // them passes behind its occluder: the error says how many endpoints there were and which rule
  // turned their pairings down. (Taken as drawn: its ends are 13 px apart, and the cleanup, which
  // reads a hand that nearly closed a loop there, closes it.)
  const OracleDrawing near_event =
      visible_contours({transformed(bean(1.5, 0.5, 1.2), rotation_x(60) * rotation_y(45), {0, 0, 0})});
  FiguralCompletionOptions as_drawn;
  as_drawn.cleanup.enabled = false;
  try {
    (void)complete_figure(near_event.sketch, as_drawn);
    ADD_FAILURE() << "completed";
  } catch (const UncompletableDrawing& e) {
    EXPECT_EQ(e.reason(), UncompletableDrawing::Reason::no_valid_pairing);
    EXPECT_THAT(e.what(), testing::HasSubstr("2 endpoints (2 tees, 0 cusps)"));
    EXPECT_THAT(e.what(), testing::HasSubstr("rejected: 1 by rule 1"));
  }
}

// An independent oracle: drawings computed from known surfaces.
struct OracleCase {
  const char* name;
  std::vector<SurfaceMesh> meshes;
};

std::vector<OracleCase> oracle_cases() {
  std::vector<OracleCase> c;
  c.push_back({"ellipsoid", {transformed(ellipsoid(2.0, 1.0, 0.8), rotation_z(20) * rotation_x(30), {0, 0, 0})}});
  // Tilts: seen from above (two loops), with two cusps and two tees on the inner contour, and nearly
  // edge-on, where the inner contour is one arc between two cusps.
  for (const auto& [name, tilt] : {std::pair{"torus_0", 0.0}, {"torus_66", 66.0}, {"torus_78", 78.0}})
    c.push_back({name, {transformed(torus(1.5, 0.55), rotation_x(tilt), {0, 0, 0})}});
  // A bent ellipsoid seen so that one end passes behind the body: one tee and one cusp (Figure 3.3).
  c.push_back({"bean", {transformed(bean(1.5, 0.5, 0.9), rotation_x(60) * rotation_y(-60), {0, 0, 0})}});
  c.push_back({"bean_bigger", {transformed(bean(1.95, 0.65, 1.56), rotation_x(70) * rotation_y(-60), {0, 0, 0})}});
  c.push_back({"two_ellipsoids",
               {transformed(ellipsoid(1.2, 0.8, 0.8), Eigen::Matrix3d::Identity(), {-0.6, 0, 1.0}),
                transformed(ellipsoid(1.3, 0.9, 0.7), Eigen::Matrix3d::Identity(), {0.9, 0.3, -1.0})}});
  c.push_back({"body_with_leg",
               {transformed(ellipsoid(1.8, 0.8, 0.8), Eigen::Matrix3d::Identity(), {0, 0.4, 0}),
                transformed(ellipsoid(0.3, 0.9, 0.3), rotation_z(10), {0.9, -0.6, -0.3})}});
  return c;
}

// The oracle's checks on one drawing; false when the completion failed.
bool completes_like_the_surface(const OracleDrawing& d) {
  FiguralCompletion f;
  try {
    f = complete_figure(d.sketch);
  } catch (const InvalidInput& e) {
    ADD_FAILURE() << e.what();
    return false;
  }
  EXPECT_EQ(static_cast<int>(f.junctions.tees()), d.tees);
  EXPECT_EQ(static_cast<int>(f.junctions.cusps()), d.cusps);
  if (f.configurations.empty()) {
    ADD_FAILURE() << "no configuration";
    return false;
  }
  const CompletionConfiguration& best = f.configurations[0];
  EXPECT_EQ(huffman_violations(best.drawing), std::vector<std::string>{});
  // Every closed contour's cusps (visible and hidden) pair up: the hidden cusps make the count even.
  EXPECT_EQ((d.cusps + static_cast<int>(hidden_cusps(best))) % 2, 0);
  return true;
}

TEST(FiguralCompletion, OracleDrawingsOfKnownSurfaces) {
  for (const OracleCase& oc : oracle_cases()) {
    SCOPED_TRACE(oc.name);
    const OracleDrawing d = visible_contours(oc.meshes);
    EXPECT_EQ(d.degenerate, "");
    completes_like_the_surface(d);
  }
}

// Sweeps of views, each drawing checked as above, skipping views at visual events (where features
// come closer than a person draws them apart, OracleDrawing::degenerate). The bean is bent both
// ways and seen from both sides, so the tee/cusp pair occurs in both orientations (the stroke from
// the cusp to the tee and its mirror image); the torus tilts to nearly edge-on, where the inner
// contour is one arc between two cusps (the cusp-cusp arc of Figure 3.22); two bodies and a body
// with a leg (Figure 3.28) turn about, giving tee-tee pairs.
TEST(FiguralCompletion, OracleSweepsOfViews) {
  struct View {
    std::string name;
    std::vector<SurfaceMesh> meshes;
  };
  std::vector<View> views;
  for (double bend : {0.9, 1.2})
    for (double rx : {50.0, 60.0, 70.0})
      for (double ry : {-75.0, -60.0, -45.0, 45.0, 60.0, 75.0})
        views.push_back(
            {"bean bend " + std::to_string(bend) + " rx " + std::to_string(rx) + " ry " + std::to_string(ry),
             {transformed(bean(1.5, 0.5, bend), rotation_x(rx) * rotation_y(ry), {0, 0, 0})}});
  for (double tilt = 50; tilt <= 86; tilt += 4)
    views.push_back(
        {"torus tilt " + std::to_string(tilt), {transformed(torus(1.5, 0.55), rotation_x(tilt), {0, 0, 0})}});
  // Two bodies (one in front of the other: two tees each) and a body with a leg, turned about.
  for (double rx : {0.0, 20.0, 40.0})
    for (double ry : {-40.0, 0.0, 40.0}) {
      const Eigen::Matrix3d r = rotation_x(rx) * rotation_y(ry);
      views.push_back({"two ellipsoids rx " + std::to_string(rx) + " ry " + std::to_string(ry),
                       {transformed(ellipsoid(1.2, 0.8, 0.8), r, r * Eigen::Vector3d(-0.6, 0, 1.0)),
                        transformed(ellipsoid(1.3, 0.9, 0.7), r, r * Eigen::Vector3d(0.9, 0.3, -1.0))}});
      views.push_back(
          {"body with leg rx " + std::to_string(rx) + " ry " + std::to_string(ry),
           {transformed(ellipsoid(1.8, 0.8, 0.8), r, r * Eigen::Vector3d(0, 0.4, 0)),
            transformed(ellipsoid(0.3, 0.9, 0.3), r * rotation_z(10), r * Eigen::Vector3d(0.9, -0.6, -0.3))}});
    }
  int generic = 0, with_junctions = 0;
  for (const View& v : views) {
    SCOPED_TRACE(v.name);
    const OracleDrawing d = visible_contours(v.meshes);
    if (!d.degenerate.empty()) continue;
    ++generic;
    with_junctions += d.tees + d.cusps > 0;
    completes_like_the_surface(d);
  }
  // The sweep is not vacuous: over half the views are generic (42 of 64 today) and most of those
  // need completing (30).
  EXPECT_GE(generic, 36);
  EXPECT_GE(with_junctions, 26);
}

// Where the table puts the hidden cusp against where the surface has it: on the oracle's hidden
// contour, the point where it turns back. The random-walk model knows nothing of the surface, so
// this is a loose bound that guards against regressions: over the generic tee/cusp views of the
// bean the error is today 0.55 pair distances on average, 0.99 at most (0.64 for the posterior
// mean of the meeting point, which we tried and did not ship).
TEST(FiguralCompletion, HiddenCuspsLieNearTheSurfacesOwn) {
  double total = 0, worst = 0;
  int n = 0;
  for (double bend : {0.9, 1.2})
    for (double rx : {50.0, 60.0, 70.0})
      for (double ry : {-60.0, -45.0, 45.0, 60.0}) {
        const OracleDrawing d =
            visible_contours({transformed(bean(1.5, 0.5, bend), rotation_x(rx) * rotation_y(ry), {0, 0, 0})});
        if (!d.degenerate.empty() || d.tees != 1 || d.cusps != 1) continue;
        Eigen::Vector2d truth = Eigen::Vector2d::Zero();
        double sharpest = -1;
        for (const auto& h : d.hidden)
          for (std::size_t i = 5; i + 5 < h.size(); ++i) {
            const double turn = 1 - (h[i] - h[i - 5]).normalized().dot((h[i + 5] - h[i]).normalized());
            if (turn > sharpest) {
              sharpest = turn;
              truth = h[i];
            }
          }
        const FiguralCompletion f = complete_figure(d.sketch);
        for (const HiddenContour& hc : f.configurations.at(0).hidden) {
          ASSERT_TRUE(hc.hidden_cusp.has_value());
          const double pair = (f.junctions.endpoints[static_cast<std::size_t>(hc.from)].position -
                               f.junctions.endpoints[static_cast<std::size_t>(hc.to)].position)
                                  .norm();
          const double error = (hc.hidden_cusp->position - truth).norm() / pair;
          total += error;
          worst = std::max(worst, error);
          ++n;
        }
      }
  ASSERT_GE(n, 10);
  EXPECT_LT(total / n, 0.7);
  EXPECT_LT(worst, 1.25);
}

// Drawings as a hand draws them (tests/core/hand_drawn.h: wobble, jitter, uneven spacing, tee ends
// short or past, loops that miss or overlap, contours in pieces) complete as the exact drawing does:
// the same tees and cusps, and the same hidden cusps in the best configuration.
TEST(FiguralCompletion, HandDrawnVariantsCompleteAsTheExactDrawing) {
  for (const ContourDrawing& d : named_contour_drawings()) {
    const FiguralCompletion exact = complete_figure(d.sketch);
    for (unsigned seed = 1; seed <= 10; ++seed) {
      SCOPED_TRACE(d.name + " seed " + std::to_string(seed));
      try {
        const FiguralCompletion f = complete_figure(test_hand::hand_drawn(d.sketch, seed));
        EXPECT_EQ(f.junctions.tees(), exact.junctions.tees());
        EXPECT_EQ(f.junctions.cusps(), exact.junctions.cusps());
        EXPECT_EQ(f.junctions.chains.size(), exact.junctions.chains.size());
        EXPECT_EQ(hidden_cusps(f.configurations.at(0)), hidden_cusps(exact.configurations.at(0)));
      } catch (const std::exception& e) {
        ADD_FAILURE() << e.what();
      }
    }
  }
}

// What the cleanup did is kept, and messages name the strokes as drawn: an open segment drawn in
// two pieces is one segment, "strokes 0+1".
TEST(FiguralCompletion, MessagesNameTheStrokesAsDrawn) {
  Sketch s;
  s.strokes = {line_stroke({{300, 300}, {400, 300}, {500, 302}}), line_stroke({{504, 302}, {600, 305}, {700, 300}})};
  try {
    (void)complete_figure(s);
    ADD_FAILURE() << "completed";
  } catch (const UncompletableDrawing& e) {
    EXPECT_EQ(e.reason(), UncompletableDrawing::Reason::open_segment);
    EXPECT_THAT(e.what(), testing::HasSubstr("open segment: strokes 0+1 from (300, 300)"));
  }
  const FiguralCompletion f = complete_figure(test_hand::hand_drawn(sketch("circle"), 2));
  EXPECT_TRUE(f.cleanup.changed());
  EXPECT_THAT(describe(f.cleanup), testing::HasSubstr("closed stroke"));
}

}  // namespace
}  // namespace inkshape::core
