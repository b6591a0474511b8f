#include "inkshape/core/completion/hidden_contour.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

using V = Eigen::Vector2d;

// A horizontal crossbar drawn left to right (surface above it, as the user sees it: y is down) and
// two stems ending on it and starting from it: a tee-tee pair (seed Figure 3.16a-b).
ContourJunctions two_tees(bool stems_from_below) {
  ContourJunctions j;
  const double away = stems_from_below ? 150 : -150;  // where the visible stems are, relative to y = 300
  j.chains.push_back({{V(100, 300), V(250, 300), V(400, 300), V(550, 300), V(700, 300)}, false, {0}});
  j.chains.push_back({{V(350, 300 + away), V(350, 300 + away / 2), V(350, 300)}, false, {1}});  // ends at the bar
  j.chains.push_back({{V(450, 300), V(450, 300 + away / 2), V(450, 300 + away)}, false, {2}});  // starts at the bar
  const V up(0, stems_from_below ? -1 : 1);  // onward from the stem across the bar
  j.endpoints.push_back({EndpointKind::tee, 1, false, V(350, 300), up, 0, 1});
  j.endpoints.push_back({EndpointKind::tee, 2, true, V(450, 300), up, 0, 2});
  // The crossbar's own ends are cusps (not used here).
  return j;
}

TEST(HiddenContour, TeeTeePairBehindTheOccluderIsValidAndLabeledTwo) {
  const ContourJunctions j = two_tees(true);
  const HiddenCuspTable table = HiddenCuspTable::bundled();
  const PairCompletion c = complete_pair(j, 0, 1, table);
  EXPECT_EQ(c.rule, PairRule::ok) << pair_rule_name(c.rule);
  EXPECT_EQ(c.contour.from, 0);
  EXPECT_EQ(c.contour.to, 1);
  EXPECT_EQ(c.contour.labels, std::vector<int>{2});
  EXPECT_FALSE(c.contour.hidden_cusp.has_value());
  // Passing the endpoints in the other order gives the same, oriented contour.
  EXPECT_EQ(complete_pair(j, 1, 0, table).contour.from, 0);
}

TEST(HiddenContour, OrientationEndMustMeetStart) {
  ContourJunctions j = two_tees(true);
  j.endpoints[1].at_start = false;
  EXPECT_EQ(complete_pair(j, 0, 1, HiddenCuspTable::bundled()).rule, PairRule::orientation);
}

// Rule 1: the same pair with the stems above the bar: the hidden contour would run below it, on
// the occluder's non-surface side. Everything else (orientation, crossings) is as before.
TEST(HiddenContour, Rule1TeeSide) {
  EXPECT_EQ(complete_pair(two_tees(false), 0, 1, HiddenCuspTable::bundled()).rule, PairRule::rule1_tee_side);
}

// Rule 4: a visible stroke across the path of the hidden contour.
TEST(HiddenContour, Rule4CrossesVisible) {
  ContourJunctions j = two_tees(true);
  j.chains.push_back({{V(400, 200), V(400, 290)}, false, {3}});
  EXPECT_EQ(complete_pair(j, 0, 1, HiddenCuspTable::bundled()).rule, PairRule::rule4_crosses_visible);
  // A stroke beside the path does not matter.
  j.chains.back().points = {V(600, 200), V(600, 290)};
  EXPECT_EQ(complete_pair(j, 0, 1, HiddenCuspTable::bundled()).rule, PairRule::ok);
}

// Rule 5: two tee-tee contours that interleave (350 -> 450 and 400 -> 500) cross; nested ones do not.
TEST(HiddenContour, Rule5CrossesHidden) {
  const HiddenCuspTable table = HiddenCuspTable::bundled();
  ContourJunctions j = two_tees(true);
  j.chains.push_back({{V(400, 450), V(400, 375), V(400, 300)}, false, {3}});
  j.chains.push_back({{V(500, 300), V(500, 375), V(500, 450)}, false, {4}});
  j.endpoints.push_back({EndpointKind::tee, 3, false, V(400, 300), V(0, -1), 0, 2});
  j.endpoints.push_back({EndpointKind::tee, 4, true, V(500, 300), V(0, -1), 0, 2});
  HiddenContourOptions o;
  o.endpoint_clearance_px = 3;
  const PairCompletion a = complete_pair(j, 0, 1, table, o), b = complete_pair(j, 2, 3, table, o);
  ASSERT_EQ(a.rule, PairRule::ok);
  ASSERT_EQ(b.rule, PairRule::ok);
  EXPECT_TRUE(hidden_contours_cross(a.contour, b.contour, j, o));
  const PairCompletion outer = complete_pair(j, 0, 3, table, o), inner = complete_pair(j, 2, 1, table, o);
  ASSERT_EQ(outer.rule, PairRule::ok);
  ASSERT_EQ(inner.rule, PairRule::ok);
  EXPECT_FALSE(hidden_contours_cross(outer.contour, inner.contour, j, o));
}

// A visible stroke ending at a cusp C1 = (500, 400), drawn left to right (surface above it as the user
// sees it), and a second stroke starting at a cusp C2 (seed Figure 3.16c-d): a cusp-cusp pair. At C1
// the hidden branch must leave on the surface side (rule 2) and head back along the visible branch,
// not on past the tip (rule 3).
ContourJunctions two_cusps(const V& c2, const V& c2_stroke_direction) {
  ContourJunctions j;
  j.chains.push_back({{V(200, 400), V(300, 400), V(400, 400), V(500, 400)}, false, {0}});
  j.chains.push_back({{c2, c2 + 50 * c2_stroke_direction.normalized()}, false, {1}});
  j.endpoints.push_back({EndpointKind::cusp, 0, false, V(500, 400), V(-1, 0), -1, 0});
  j.endpoints.push_back({EndpointKind::cusp, 1, true, c2, c2_stroke_direction.normalized(), -1, 0});
  return j;
}

TEST(HiddenContour, Rules2And3AtACusp) {
  const HiddenCuspTable table = HiddenCuspTable::bundled();
  auto rule = [&](const V& c2, const V& dir) { return complete_pair(two_cusps(c2, dir), 0, 1, table).rule; };
  // Back and up to C2 above the stroke: on the surface side. Mirrored below it: rule 2.
  EXPECT_EQ(rule(V(300, 250), V(0, 1)), PairRule::ok);
  EXPECT_EQ(rule(V(300, 550), V(0, -1)), PairRule::rule2_cusp_side);
  // C2 far ahead beyond the tip (slightly on the surface side): the branch would run on past C1.
  EXPECT_EQ(rule(V(1400, 390), V(1, 0)), PairRule::rule3_cusp_direction);
}

// Rule 2 is judged against the visible branch, not its tangent line: a branch that curves up as it
// leaves the cusp (here leftward, hidden branch on the user's right, i.e. above) puts a probe 5 px
// above the tangent line but below the branch on the wrong side.
TEST(HiddenContour, Rule2FollowsACurvedBranch) {
  const V cusp(500, 400), direction(-1, 0), branch_abreast(400, 390);
  EXPECT_EQ(cusp_branch_rule(cusp, direction, BranchSide::right, V(400, 395), cusp), PairRule::ok);
  EXPECT_EQ(cusp_branch_rule(cusp, direction, BranchSide::right, V(400, 395), branch_abreast),
            PairRule::rule2_cusp_side);
  EXPECT_EQ(cusp_branch_rule(cusp, direction, BranchSide::right, V(400, 385), branch_abreast), PairRule::ok);
  EXPECT_EQ(cusp_branch_rule(cusp, direction, BranchSide::left, V(400, 395), branch_abreast), PairRule::ok);
  // A margin asks for that much clearance.
  EXPECT_EQ(cusp_branch_rule(cusp, direction, BranchSide::right, V(400, 385), branch_abreast, 6.0),
            PairRule::rule2_cusp_side);
}

// docs/contour_labels.md §3.4: a visible stroke that reaches 1.5 px into the hidden contour, 20 px
// above the tee it leaves, breaks Rule 4 as drawn; with the ends' directions as uncertain as a
// hand's (8 degrees) the contour is shaped again to pass beside it, its ends turned by no more.
TEST(HiddenContour, ADirectionToleranceShapesTheContourAroundAMarginalCrossing) {
  ContourJunctions j = two_tees(true);
  const HiddenCuspTable table = HiddenCuspTable::bundled();
  double wall_x = 0, best = 1e9;  // where the contour rises through y = 280, near its start
  for (const V& p : complete_pair(j, 0, 1, table).contour.polyline(256))
    if (p.x() < 400 && std::abs(p.y() - 280) < best) best = std::abs(p.y() - 280), wall_x = p.x();
  j.chains.push_back({{V(300, 280), V(wall_x + 1.5, 280)}, false, {3}});
  EXPECT_EQ(complete_pair(j, 0, 1, table).rule, PairRule::rule4_crosses_visible);
  HiddenContourOptions o;
  o.direction_tolerance = 8 * M_PI / 180;
  const PairCompletion c = complete_pair(j, 0, 1, table, o);
  ASSERT_EQ(c.rule, PairRule::ok) << pair_rule_name(c.rule);
  const CubicBezier& b = c.contour.pieces.front();
  const V leaving = (b.p[1] - b.p[0]).normalized(), arriving = (b.p[3] - b.p[2]).normalized();
  EXPECT_LE(std::acos(std::clamp(leaving.dot(j.endpoints[0].direction), -1.0, 1.0)), o.direction_tolerance + 1e-9);
  // It arrives heading into the stem that starts there, against that endpoint's outward direction.
  EXPECT_LE(std::acos(std::clamp(-arriving.dot(j.endpoints[1].direction), -1.0, 1.0)), o.direction_tolerance + 1e-9);
  // A crossing far inside the arc is no hand's error: the stroke still turns the pair down.
  j.chains.back().points.back().x() = wall_x + 25;
  EXPECT_EQ(complete_pair(j, 0, 1, table, o).rule, PairRule::rule4_crosses_visible);
}

}  // namespace
}  // namespace inkshape::core
