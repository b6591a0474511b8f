#include "inkshape/core/scene/control_point_drag.h"

#include <gtest/gtest.h>

#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/scene/session.h"
#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

struct BeanSession {
  Session session{[] {
    SessionOptions o;
    o.canvas = sketch("bean").canvas;
    return o;
  }()};
  PartId bean = kNoPart;
  ContourModelling modelling{session.options().canvas, session.options().contour};

  BeanSession() {
    session.apply(op::ModeOp{Mode::contour});
    session.apply(op::ContourStroke{sketch("bean").strokes[0]});
    bean = session.apply(op::Complete{}).created[0];
  }
  /// The bean's hidden control point 1 of piece `piece` (piece 2 is seed Figure 3.17's label-1 piece).
  Eigen::Vector2d handle(int piece = 1) const {
    return complete_figure(sketch("bean")).configurations[0].hidden[0].pieces[static_cast<std::size_t>(piece)].p[1];
  }
};

TEST(ControlPointDrag, BeginsOnlyNearAHandleOfAContourSurface) {
  BeanSession b;
  const auto drag = ControlPointDrag::begin(b.session.scene(), b.bean, b.handle() + Eigen::Vector2d(3, 3), b.modelling);
  ASSERT_TRUE(drag.has_value());
  EXPECT_EQ(drag->point().hidden, 0);
  EXPECT_EQ(drag->point().piece, 1);
  EXPECT_EQ(drag->point().control, 1);
  EXPECT_EQ(drag->point().position, b.handle());
  EXPECT_FALSE(drag->finish().has_value());  // not moved yet
  EXPECT_FALSE(ControlPointDrag::begin(b.session.scene(), b.bean, {5, 5}, b.modelling).has_value());
  b.session.apply(op::ModeOp{Mode::blobs});
  const PartId blob = b.session.apply(op::StrokeOp{circle_stroke(150, 150, 60)}).created[0];
  EXPECT_FALSE(ControlPointDrag::begin(b.session.scene(), blob, {150, 150}, b.modelling, 1e9).has_value());
  EXPECT_FALSE(ControlPointDrag::begin(b.session.scene(), 999, {150, 150}, b.modelling).has_value());
}

// What the drag showed is what the session builds when it ends: the same mesh, bit for bit.
TEST(ControlPointDrag, ThePreviewIsTheMeshTheSessionBuildsAtTheEnd) {
  BeanSession b;
  auto drag = ControlPointDrag::begin(b.session.scene(), b.bean, b.handle(), b.modelling);
  ASSERT_TRUE(drag.has_value());
  (void)drag->move_to(b.handle() + Eigen::Vector2d(2, -1));
  const Mesh preview = drag->move_to(b.handle() + Eigen::Vector2d(6, -4));
  const MeshTopology t = mesh_topology(preview);
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(drag->configuration().hidden[0].pieces[1].p[1], b.handle() + Eigen::Vector2d(6, -4));
  const std::optional<op::MoveControlPoint> done = drag->finish();
  ASSERT_TRUE(done.has_value());
  b.session.apply(*done);
  const Mesh& built = b.session.scene().part(b.bean).mesh();
  EXPECT_EQ(built.positions, preview.positions);
  EXPECT_EQ(built.triangles, preview.triangles);
  ASSERT_EQ(b.session.scene().part(b.bean).contour()->moves.size(), 1u);
}

// A position past the outline breaks Rule 4: refused with the rule's name, and the drag keeps its
// last valid position (the point snaps back); the session is not touched.
TEST(ControlPointDrag, AnInvalidPositionSnapsBackToTheLastValidOne) {
  BeanSession b;
  const Scene before = b.session.scene();
  auto drag = ControlPointDrag::begin(b.session.scene(), b.bean, b.handle(0), b.modelling);
  ASSERT_TRUE(drag.has_value());
  const Eigen::Vector2d valid = b.handle(0) + Eigen::Vector2d(3, -2);
  (void)drag->move_to(valid);
  try {
    (void)drag->move_to({560, 100});
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("rule 4"), std::string::npos) << e.what();
  }
  EXPECT_EQ(drag->point().position, valid);
  EXPECT_EQ(drag->configuration().hidden[0].pieces[0].p[1], valid);
  EXPECT_EQ(drag->finish()->move.position, valid);
  EXPECT_EQ(b.session.scene(), before);
}

}  // namespace
}  // namespace inkshape::core
