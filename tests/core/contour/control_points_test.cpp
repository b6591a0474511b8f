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

}  // namespace
}  // namespace inkshape::core
