#include "inkshape/host/daemon/contour_overlay.h"

#include <gtest/gtest.h>

#include "inkshape/core/contour/control_points.h"
#include "inkshape/core/io/sketch_json.h"

#include "test_data.h"

namespace inkshape::host {
namespace {

core::Sketch sketch(const std::string& name) {
  return core::parse_sketch_json(test::read_file("sketches/" + name + ".json"));
}

std::size_t count(const protocol::Overlay& ov, std::uint8_t label) {
  std::size_t n = 0;
  for (const auto& c : ov.curves) n += c.label == label;
  return n;
}

Eigen::Vector2d centre(const protocol::Overlay::Curve& c) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k + 1 < c.points.size(); ++k) sum += Eigen::Vector2d(c.points[k][0], c.points[k][1]);
  return sum / static_cast<double>(c.points.size() - 1);  // closed: the last point repeats the first
}

TEST(ContourOverlay, ADrawingShowsItsContoursAndWhenCompletedItsHiddenOnes) {
  const core::Sketch bean = sketch("bean");
  const protocol::Overlay drawn = drawing_overlay(bean.strokes, nullptr);
  ASSERT_EQ(drawn.curves.size(), 1u);
  EXPECT_EQ(drawn.curves[0].label, overlay_label::drawn);
  ASSERT_EQ(drawn.curves[0].points.size(), bean.strokes[0].points.size());
  EXPECT_FLOAT_EQ(drawn.curves[0].points[5][0], static_cast<float>(bean.strokes[0].points[5].x));

  const core::FiguralCompletion f = core::complete_figure(bean);
  const protocol::Overlay ov = drawing_overlay(bean.strokes, &f.configurations[0].drawing);
  EXPECT_EQ(count(ov, overlay_label::drawn), 1u);
  EXPECT_GE(count(ov, 1), 1u);  // the hidden contour's label-1 piece (seed Figure 3.17)
  EXPECT_GE(count(ov, 2), 1u);  // ... and its label-2 piece
  ASSERT_EQ(count(ov, overlay_label::hidden_cusp), 1u);
  for (const auto& c : ov.curves) {
    if (c.label == overlay_label::hidden_cusp) {
      EXPECT_LT((centre(c) - f.configurations[0].hidden[0].hidden_cusp->position).norm(), 1e-3);
    }
  }
  EXPECT_EQ(count(ov, overlay_label::handle), 0u);
}

// Editing (seed §3.8): one handle around each movable control point, and the hidden contours.
TEST(ContourOverlay, ASurfaceBeingEditedShowsAHandleAtEachMovablePoint) {
  const core::FiguralCompletion f = core::complete_figure(sketch("bean"));
  const core::CompletionConfiguration& c = f.configurations[0];
  const protocol::Overlay ov = handles_overlay(c);
  const std::vector<core::ControlPointMove> points = core::movable_control_points(c);
  ASSERT_EQ(count(ov, overlay_label::handle), points.size());
  EXPECT_EQ(count(ov, overlay_label::drawn), 0u);
  EXPECT_EQ(count(ov, overlay_label::hidden_cusp), 1u);
  std::size_t k = 0;
  for (const auto& curve : ov.curves) {
    if (curve.label != overlay_label::handle) continue;
    EXPECT_LT((centre(curve) - points[k].position).norm(), 1e-3);
    EXPECT_NEAR(curve.points[1][0] - curve.points[0][0], 2 * kHandleRadius, 1e-4);
    ++k;
  }
}

}  // namespace
}  // namespace inkshape::host
