#include "inkshape/core/contour/control_points.h"

#include <gtest/gtest.h>

#include "inkshape/core/completion/huffman_validator.h"
#include "inkshape/core/sketch/errors.h"

#include "contour_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// The bean's hidden contour: piece 1 from the tee to the hidden cusp (label 2), piece 2 on to the
// visible cusp (label 1).
TEST(ControlPoints, AMoveKeepsTheOtherPairsAndRelabelsTheDrawing) {
  FiguralCompletion f = complete_figure(sketch("bean"));
  const CompletionConfiguration before = f.configurations[0];
  const Eigen::Vector2d to = before.hidden[0].pieces[1].p[1] + Eigen::Vector2d(6, -4);
  apply_control_point_moves(f, 0, {{0, 1, 1, to}});
  const CompletionConfiguration& after = f.configurations[0];
  EXPECT_EQ(after.hidden[0].pieces[1].p[1], to);
  EXPECT_EQ(after.hidden[0].pieces[0].p, before.hidden[0].pieces[0].p);
  EXPECT_EQ(after.hidden[0].labels, before.hidden[0].labels);
  EXPECT_EQ(huffman_violations(after.drawing), std::vector<std::string>{});
  EXPECT_NE(after.drawing.edges.size(), 0u);
}

TEST(ControlPoints, AMoveThatBreaksARuleIsRefusedAndChangesNothing) {
  FiguralCompletion f = complete_figure(sketch("bean"));
  const auto before = f.configurations[0].hidden[0].pieces[0].p;
  try {
    apply_control_point_moves(f, 0, {{0, 0, 1, {560, 100}}});
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("breaks rule 4 (crosses a visible contour)"), std::string::npos) << e.what();
  }
  EXPECT_EQ(f.configurations[0].hidden[0].pieces[0].p, before);
  EXPECT_THROW(apply_control_point_moves(f, 0, {{0, 0, 3, {600, 300}}}), InvalidInput);  // control 3
  EXPECT_THROW(apply_control_point_moves(f, 0, {{0, 2, 1, {600, 300}}}), InvalidInput);  // piece 3
}

// The handles are the inner control points of every piece; moving each to where it is changes nothing.
TEST(ControlPoints, TheMovablePointsAreTheInnerControlPointsOfEveryPiece) {
  FiguralCompletion f = complete_figure(sketch("bean"));
  const CompletionConfiguration before = f.configurations[0];
  const std::vector<ControlPointMove> handles = movable_control_points(before);
  ASSERT_EQ(handles.size(), 4u);  // 2 pieces x control points 1 and 2
  for (const ControlPointMove& h : handles) {
    const CubicBezier& piece =
        before.hidden.at(static_cast<std::size_t>(h.hidden)).pieces.at(static_cast<std::size_t>(h.piece));
    EXPECT_EQ(h.position, piece.p.at(static_cast<std::size_t>(h.control)));
  }
  apply_control_point_moves(f, 0, handles);
  EXPECT_EQ(f.configurations[0].hidden[0].pieces[0].p, before.hidden[0].pieces[0].p);
  EXPECT_EQ(f.configurations[0].hidden[0].pieces[1].p, before.hidden[0].pieces[1].p);
}

TEST(ControlPoints, APointMovedAgainKeepsItsLastPositionOnly) {
  const ControlPointMove a{0, 1, 1, {1, 2}}, b{0, 1, 2, {3, 4}}, a2{0, 1, 1, {5, 6}};
  EXPECT_EQ(with_move({a, b}, a2), (std::vector<ControlPointMove>{b, a2}));
  EXPECT_EQ(with_move({a}, b), (std::vector<ControlPointMove>{a, b}));
  EXPECT_EQ(with_move({}, a), std::vector<ControlPointMove>{a});
}

}  // namespace
}  // namespace inkshape::core
