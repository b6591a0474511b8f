#include "inkshape/core/scene/curve_operations.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/io/session_json.h"
#include "inkshape/core/scene/curve_parts.h"
#include "inkshape/core/scene/session.h"
#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"
#include "curves/curve_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

Stroke stroke_of(const std::vector<Eigen::Vector2d>& pts, const std::vector<double>& pressure = {}) {
  Stroke s;
  for (std::size_t i = 0; i < pts.size(); ++i)
    s.points.push_back({pts[i].x(), pts[i].y(), pressure.empty() ? 0.0 : pressure[i], 0.0});
  s.has_pressure = !pressure.empty();
  return s;
}

/// The tail's backbone as drawn in the sketching view: from inside the body out to the right.
std::vector<Eigen::Vector2d> tail_drawing() {
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i <= 60; ++i) {
    const double u = i / 60.0;
    p.emplace_back(470 + 330 * u, 400 - 90 * u + 25 * std::sin(3 * u));
  }
  return p;
}

/// The tail as it should be in 3D: the drawing lifted out of its plane by a bump (Figure 5.5).
Eigen::Vector3d tail_target(const Camera& front, const Eigen::Vector2d& q, double u) {
  return front.on_view_plane(q) + Eigen::Vector3d(0, 0, 0.9 * std::sin(M_PI * u));
}

/// A view looking along `direction` (the eye behind it), up as close to world y as it can be.
op::ViewOp looking_along(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d toward = -direction.normalized();
  const Eigen::Vector3d right = Eigen::Vector3d::UnitY().cross(toward).normalized();
  op::ViewOp v;
  v.rotation.row(0) = right.transpose();
  v.rotation.row(1) = toward.cross(right).transpose();
  v.rotation.row(2) = toward.transpose();
  return v;
}

struct LizardTail {
  Session session{[] {
    SessionOptions o;
    o.canvas = {1024, 768};
    return o;
  }()};
  PartId body = kNoPart, tail = kNoPart;
  std::vector<Eigen::Vector3d> target;

  /// Body blob, tail backbone, orbit, redraw from the side.
  void draw_and_redraw() {
    body = session.apply(op::StrokeOp{circle_stroke(400, 384, 120)}).created[0];
    session.apply(op::ModeOp{Mode::curves});
    const Camera front{session.view()};
    const std::vector<Eigen::Vector2d> drawing = tail_drawing();
    tail = session.apply(op::CurveStroke{stroke_of(drawing)}).created[0];
    const std::vector<Eigen::Vector3d> drawn = world_curve(session.scene(), tail);
    // The stroke's points were resampled: the target of each is its place on the drawing, lifted.
    for (std::size_t i = 0; i < drawn.size(); ++i) {
      const Eigen::Vector2d q = front.project(drawn[i]).head<2>();
      target.push_back(tail_target(front, q, static_cast<double>(i) / static_cast<double>(drawn.size() - 1)));
    }
    session.apply(op::ViewOp{camera(80, 20).view.rotation});
    session.apply(op::Redraw{tail, stroke_of(drawn_in_view(target, Camera{session.view()}))});
  }
  static std::vector<Eigen::Vector2d> drawn_in_view(const std::vector<Eigen::Vector3d>& c, const Camera& cam) {
    return drawn(c, cam);
  }
};

// seed §5.1.2: the tail drawn from the front and redrawn from the side comes back in 3D.
TEST(CurveOperations, ATailDrawnAndRedrawnComesBackInThreeDimensions) {
  LizardTail t;
  t.draw_and_redraw();
  const std::vector<Eigen::Vector3d> got = world_curve(t.session.scene(), t.tail);
  EXPECT_LT(mean_distance(got, t.target) / length(t.target), 0.01);
  EXPECT_EQ(t.session.selected(), t.tail);
  EXPECT_EQ(t.session.scene().part(t.tail).parent, t.body);  // drawn from the body: its child (seed §4.3.2)
  const CurvePayload* c = t.session.scene().part(t.tail).curve();
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->drawn_in.view.rotation, t.session.view().rotation);  // the redraw's view is the last
  const MeshTopology topo = mesh_topology(t.session.scene().part(t.tail).mesh());
  EXPECT_TRUE(topo.closed && topo.manifold);
}

// seed §5.1.2's simple editing, from a third view: a point, a segment, the whole curve and a shear
// move along the epipolar lines of the view the curve was last drawn in, which sees it unchanged.
TEST(CurveOperations, EditsMoveAlongTheEpipolarLinesOfTheLastView) {
  LizardTail t;
  t.draw_and_redraw();
  const Camera drawn_in = t.session.scene().part(t.tail).curve()->drawn_in;
  const std::vector<Eigen::Vector3d> before = world_curve(t.session.scene(), t.tail);
  t.session.apply(op::ViewOp{camera(-30, -10).view.rotation});
  const Camera now{t.session.view()};
  auto to = [&](int i, double along) {
    const Eigen::Vector3d p = world_curve(t.session.scene(), t.tail)[static_cast<std::size_t>(i)];
    return Eigen::Vector2d(now.project(p + along * drawn_in.sight_line(p).direction).head<2>());
  };
  t.session.apply(op::MovePoint{t.tail, 10, -1, to(10, 0.2)});
  t.session.apply(op::MovePoint{t.tail, 20, 25, to(20, -0.1)});
  t.session.apply(op::TranslateCurve{t.tail, 5, to(5, 0.05)});
  t.session.apply(op::Shear{t.tail, 15, to(15, 0.3)});
  const std::vector<Eigen::Vector3d> after = world_curve(t.session.scene(), t.tail);
  double moved = 0, seen = 0;
  for (std::size_t i = 0; i < after.size(); ++i) {
    moved = std::max(moved, (after[i] - before[i]).norm());
    seen = std::max(seen, (drawn_in.project(after[i]) - drawn_in.project(before[i])).head<2>().norm());
  }
  EXPECT_GT(moved, 0.1);
  EXPECT_LT(seen, 1e-6);
  EXPECT_LT((now.project(after[15]).head<2>() - to(15, 0)).norm(), 1e-6);  // the shear's point is where it was dragged
  EXPECT_THROW(t.session.apply(op::Shear{t.tail, 0, to(0, 0.1)}), InvalidInput);
}

// seed §5.1.3 and §4.2: a section drawn on the plane normal to the tail's start, the cylinder,
// then a merge with the body: one closed component. The whole session replays to the same meshes.
TEST(CurveOperations, ASectionedCylinderBecomesABlobThatMergesWithTheBody) {
  LizardTail t;
  t.draw_and_redraw();
  const std::vector<Eigen::Vector3d> backbone = world_curve(t.session.scene(), t.tail);
  const Eigen::Vector3d along = backbone[1] - backbone[0];
  t.session.apply(looking_along(along));
  const Camera c{t.session.view()};
  const Eigen::Vector2d centre = c.project(backbone[0]).head<2>();
  std::vector<Eigen::Vector2d> ring;
  for (int k = 0; k < 40; ++k)
    ring.push_back(centre + 45 * Eigen::Vector2d(std::cos(k * M_PI / 20), std::sin(k * M_PI / 20)));
  t.session.apply(op::CrossSectionOp{t.tail, 0, stroke_of(ring)});
  ASSERT_EQ(t.session.scene().part(t.tail).curve()->sections.size(), 1u);
  t.session.apply(op::Cylinder{t.tail, 0.25, 0.3});  // tapered
  const Part& tail = t.session.scene().part(t.tail);
  ASSERT_NE(tail.blob(), nullptr);
  EXPECT_EQ(tail.origin, "cylinder");
  const MeshTopology tube = mesh_topology(tail.mesh());
  EXPECT_TRUE(tube.closed && tube.manifold && tube.oriented);
  EXPECT_EQ(tube.genus, 0);
  EXPECT_EQ(tube.components, 1);
  const PartId merged = t.session.apply(op::Merge{{t.body, t.tail}}).created.at(0);
  const MeshTopology one = mesh_topology(t.session.scene().part(merged).mesh());
  EXPECT_TRUE(one.closed && one.manifold);
  EXPECT_EQ(one.components, 1);
  EXPECT_EQ(one.genus, 0);

  const Session replayed = replay_session(
      parse_session_json(to_session_json(t.session.options().canvas, t.session.log())), t.session.options());
  ASSERT_EQ(replayed.scene().ids(), t.session.scene().ids());
  EXPECT_EQ(replayed.scene().part(merged).mesh().positions, t.session.scene().part(merged).mesh().positions);
}

// Beyond the seed: with no section, the pen's pressure along the backbone sets the tube's radius.
TEST(CurveOperations, WithoutASectionThePensPressureSetsTheRadius) {
  Session s;
  s.apply(op::ModeOp{Mode::curves});
  std::vector<Eigen::Vector2d> pts;
  std::vector<double> pressure;
  for (int i = 0; i <= 50; ++i) {
    pts.emplace_back(300 + 8 * i, 384);
    pressure.push_back(1.0 - 0.8 * i / 50.0);  // heavy at the start, light at the end
  }
  const PartId id = s.apply(op::CurveStroke{stroke_of(pts, pressure)}).created[0];
  s.apply(op::Cylinder{id, 0.3});
  const Mesh& m = s.scene().part(id).mesh();
  const Eigen::Isometry3d to_world = s.scene().world_transform(id);
  // Thickness (world y extent) near the start and near the end of the tube.
  auto thickness = [&](double x_px) {
    const double x = Camera{s.view()}.on_view_plane({x_px, 384}).x();
    double lo = 1e9, hi = -1e9;
    for (const auto& p : m.positions) {
      const Eigen::Vector3d w = to_world * p;
      if (std::abs(w.x() - x) < 0.03) lo = std::min(lo, w.y()), hi = std::max(hi, w.y());
    }
    return hi - lo;
  };
  EXPECT_NEAR(thickness(340), 2 * 0.3 * 0.92, 0.06);
  EXPECT_NEAR(thickness(660), 2 * 0.3 * 0.28, 0.06);
}

TEST(CurveOperations, BadInputsSayWhatIsWrongAndChangeNothing) {
  LizardTail t;
  t.draw_and_redraw();
  const Scene before = t.session.scene();
  auto message = [&](const Operation& o) {
    try {
      t.session.apply(o);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(message(op::Redraw{t.body, stroke_of({{1, 1}, {5, 5}})}), testing::HasSubstr("is not a curve"));
  EXPECT_THAT(message(op::CrossSectionOp{t.tail, 999, stroke_of({{1, 1}, {5, 5}, {1, 5}})}),
              testing::HasSubstr("has no point 1000"));
  // From the front, the plane normal to the tail at the top of its bump (where it runs level with
  // the canvas) is seen edge-on.
  t.session.apply(op::ViewOp{});
  const int top = static_cast<int>(t.target.size() / 2);
  EXPECT_THAT(message(op::CrossSectionOp{t.tail, top, stroke_of({{600, 380}, {640, 400}, {600, 420}})}),
              testing::HasSubstr("edge-on"));
  EXPECT_THAT(message(op::CurveStroke{stroke_of({{3, 3}, {3, 3}})}), testing::HasSubstr("two distinct points"));
  EXPECT_THAT(message(op::Cylinder{t.tail, -1}), testing::HasSubstr("must be positive"));
  EXPECT_EQ(t.session.scene(), before);
}

}  // namespace
}  // namespace inkshape::core
