#include "inkshape/host/daemon/curve_overlay.h"

#include <gtest/gtest.h>

#include "inkshape/core/curves/epipolar_lines.h"
#include "inkshape/core/scene/curve_parts.h"

#include "core/curves/curve_fixtures.h"

namespace inkshape::host {
namespace {

namespace fx = core::test_fixtures;

std::vector<const protocol::Overlay::Curve*> with_label(const protocol::Overlay& ov, std::uint8_t label) {
  std::vector<const protocol::Overlay::Curve*> out;
  for (const auto& c : ov.curves)
    if (c.label == label) out.push_back(&c);
  return out;
}

Eigen::Vector2d at(const std::array<float, 2>& p) { return {p[0], p[1]}; }

struct CordScene {
  core::Scene scene;
  std::vector<Eigen::Vector3d> world;
  CordScene() {
    const auto stroke = fx::drawn(fx::sampled(fx::cord, 40), fx::camera(0));
    core::add_curve(scene, fx::on_view_plane(stroke, fx::camera(0)), std::vector<double>(stroke.size(), 1),
                    fx::camera(0), "curve1");
    world = core::world_curve(scene, 1);
  }
};

// In the view it was drawn in, the curve alone: its lines would be points.
TEST(CurveOverlay, InItsOwnViewTheCurveShowsWithoutLines) {
  const CordScene s;
  const protocol::Overlay ov = curve_overlay(s.scene, 1, fx::camera(0), std::nullopt);
  ASSERT_EQ(ov.curves.size(), 1u);
  EXPECT_EQ(ov.curves[0].label, overlay_label::curve);
  ASSERT_EQ(ov.curves[0].points.size(), s.world.size());
  EXPECT_TRUE(curve_overlay(s.scene, 7, fx::camera(0), std::nullopt).curves.empty());  // no such curve
}

// seed §5.1.1: once the view turns, each point's epipolar line, across the canvas, through the
// point's image and along the image of the first view's sight line through it.
TEST(CurveOverlay, ATurnedViewShowsEachPointsEpipolarLineAcrossTheCanvas) {
  const CordScene s;
  const core::Camera turned = fx::camera(0, 60);
  const protocol::Overlay ov = curve_overlay(s.scene, 1, turned, std::nullopt);
  const auto lines = with_label(ov, overlay_label::epipolar_line);
  ASSERT_EQ(lines.size(), s.world.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Eigen::Vector2d a = at(lines[i]->points[0]), b = at(lines[i]->points[1]);
    const Eigen::Vector2d p = turned.project(s.world[i]).head<2>();
    const Eigen::Vector2d q =
        turned.project(s.world[i] + 0.5 * Eigen::Vector3d::UnitZ()).head<2>();  // on the sight line
    const Eigen::Vector2d d = (b - a).normalized();
    for (const Eigen::Vector2d& x : {p, q}) {
      const Eigen::Vector2d r = x - a;
      EXPECT_LT(std::abs(r.x() * d.y() - r.y() * d.x()), 1e-2) << i;  // on the line
    }
    for (const Eigen::Vector2d& end : {a, b}) {  // the ends on the canvas's border
      const double border = std::min({end.x(), end.y(), 1024 - end.x(), 768 - end.y()});
      EXPECT_NEAR(border, 0, 1e-2) << i;
    }
  }
  EXPECT_EQ(with_label(ov, overlay_label::curve).size(), 1u);
}

// seed §5.1.2: the gray square a section is drawn on, normal to the curve at the point: seen
// along the curve it is a square of its full size around the point's image.
TEST(CurveOverlay, ThePickedPointShowsTheSectionSquareNormalToTheCurve) {
  const CordScene s;
  const std::size_t i = 12;
  const Eigen::Vector3d t = (s.world[i + 1] - s.world[i - 1]).normalized();
  core::Camera along = fx::camera(0);
  along.view.rotation.row(2) = t.transpose();
  along.view.rotation.row(0) = Eigen::Vector3d::UnitY().cross(t).normalized().transpose();
  along.view.rotation.row(1) = along.view.rotation.row(2).cross(along.view.rotation.row(0));
  const protocol::Overlay ov = curve_overlay(s.scene, 1, along, CurvePoint{1, static_cast<int>(i)});
  const auto squares = with_label(ov, overlay_label::section_plane);
  ASSERT_EQ(squares.size(), 1u);
  ASSERT_EQ(squares[0]->points.size(), 5u);
  const Eigen::Vector2d centre = along.project(s.world[i]).head<2>();
  const double side = 2 * kSectionSquareHalf * along.view.pixels_per_unit();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int k = 0; k < 4; ++k) {
    mean += at(squares[0]->points[static_cast<std::size_t>(k)]) / 4;
    // The frame turns a little between the point's edges: nearly square, nearly full size.
    EXPECT_NEAR(
        (at(squares[0]->points[static_cast<std::size_t>(k + 1)]) - at(squares[0]->points[static_cast<std::size_t>(k)]))
            .norm(),
        side, 0.05 * side);
  }
  EXPECT_LT((mean - centre).norm(), 0.5);
}

// A drag's preview: the curve where the drag puts it, over the lines of where it was.
TEST(CurveOverlay, APreviewShowsTheMovedCurveOverItsOwnLines) {
  const CordScene s;
  const core::Camera turned = fx::camera(0, 60);
  std::vector<Eigen::Vector3d> moved = s.world;
  for (auto& p : moved) p.z() += 0.3;
  const protocol::Overlay ov = curve_overlay(s.scene, 1, turned, std::nullopt, &moved);
  const protocol::Overlay still = curve_overlay(s.scene, 1, turned, std::nullopt);
  const auto curve = with_label(ov, overlay_label::curve);
  ASSERT_EQ(curve.size(), 1u);
  for (std::size_t i = 0; i < moved.size(); ++i)
    EXPECT_LT((at(curve[0]->points[i]) - turned.project(moved[i]).head<2>()).norm(), 1e-3);
  EXPECT_EQ(with_label(ov, overlay_label::epipolar_line).size(), s.world.size());
  for (std::size_t k = 0; k < s.world.size(); ++k)
    EXPECT_EQ(*with_label(ov, overlay_label::epipolar_line)[k], *with_label(still, overlay_label::epipolar_line)[k]);
}

}  // namespace
}  // namespace inkshape::host
