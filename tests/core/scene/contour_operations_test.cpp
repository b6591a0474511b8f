#include "inkshape/core/scene/contour_operations.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/scene/session.h"
#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

Session contour_session() {
  SessionOptions o;
  o.canvas = sketch("bean").canvas;
  Session s(o);
  s.apply(op::ModeOp{Mode::contour});
  return s;
}

TEST(ContourOperations, StrokesCompleteAtOnceAndCompleteBuildsOneSurface) {
  Session s = contour_session();
  const OperationResult drawn = s.apply(op::ContourStroke{sketch("bean").strokes[0]});
  EXPECT_EQ(drawn.message, "1 tee, 1 cusp; 1 configuration");
  EXPECT_EQ(s.scene().size(), 0u);
  const OperationResult built = s.apply(op::Complete{});
  ASSERT_EQ(built.created.size(), 1u);
  const Part& p = s.scene().part(built.created[0]);
  ASSERT_NE(p.contour(), nullptr);
  EXPECT_EQ(p.contour()->strokes, sketch("bean").strokes);
  EXPECT_EQ(s.selected(), p.id);
  const MeshTopology t = mesh_topology(p.mesh());
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_EQ(t.genus, 0);
  // A new drawing begins: completing again has nothing to build.
  EXPECT_THROW(s.apply(op::Complete{}), InvalidOperation);
}

// A drawing in progress often cannot be completed yet: the stroke is kept and the reason shown; only
// completing it fails, with the reason, and leaves everything as it was.
TEST(ContourOperations, AnIncompleteDrawingSaysWhyAndIsNotBuilt) {
  Session s = contour_session();
  const OperationResult r = s.apply(op::ContourStroke{sketch("open_segment").strokes[0]});
  EXPECT_NE(r.message.find("not completable yet: open segment"), std::string::npos) << r.message;
  const std::size_t log = s.log().size();
  try {
    s.apply(op::Complete{});
    FAIL() << "no error";
  } catch (const UncompletableDrawing& e) {
    EXPECT_EQ(e.reason(), UncompletableDrawing::Reason::open_segment);
  }
  EXPECT_EQ(s.scene().size(), 0u);
  EXPECT_EQ(s.log().size(), log);
  EXPECT_THROW(s.apply(op::ContourStroke{Stroke{{{10, 10}, {10, 10}}}}), InvalidInput);
}

TEST(ContourOperations, ChoosingAnAlternativeRebuildsThePartInPlace) {
  Session s = contour_session();
  s.apply(op::ContourStroke{sketch("bean").strokes[0]});
  const PartId id = s.apply(op::Complete{}).created[0];
  s.apply(op::Translate{id, 30, 10, false, {0, 0}});
  const Scene before = s.scene();
  s.apply(op::ChooseAlternative{id, 0});
  EXPECT_EQ(s.scene().ids(), before.ids());
  EXPECT_TRUE(s.scene().world_transform(id).isApprox(before.world_transform(id)));
  ASSERT_EQ(s.scene().part(id).mesh().positions.size(), before.part(id).mesh().positions.size());
  for (std::size_t v = 0; v < before.part(id).mesh().positions.size(); ++v)
    EXPECT_LT((s.scene().part(id).mesh().positions[v] - before.part(id).mesh().positions[v]).norm(), 1e-9);
  // The bean has one configuration: a second does not exist, and nothing changes.
  const Scene rebuilt = s.scene();
  EXPECT_THROW(s.apply(op::ChooseAlternative{id, 1}), InvalidInput);
  EXPECT_EQ(s.scene(), rebuilt);
  s.apply(op::StrokeOp{circle_stroke(150, 150, 60)});
  EXPECT_THROW(s.apply(op::ChooseAlternative{kNoPart, 0}), InvalidOperation);  // a blob is selected
}

// Both kinds of parts live in one scene; undo across a mode switch restores the previous state
// exactly, the drawing in progress included.
TEST(ContourOperations, ModesShareTheSceneAndUndoCrossesThem) {
  SessionOptions o;
  o.canvas = sketch("bean").canvas;
  Session s(o);
  s.apply(op::StrokeOp{circle_stroke(150, 150, 60)});
  const Scene blobs_only = s.scene();
  s.apply(op::ModeOp{Mode::contour});
  s.apply(op::ContourStroke{sketch("bean").strokes[0]});
  s.apply(op::Complete{});
  EXPECT_EQ(s.scene().size(), 2u);
  int blobs = 0, contours = 0;
  for (PartId id : s.scene().ids()) {
    blobs += s.scene().part(id).blob() != nullptr;
    contours += s.scene().part(id).contour() != nullptr;
  }
  EXPECT_EQ(blobs, 1);
  EXPECT_EQ(contours, 1);
  s.apply(op::Undo{});  // the completion
  EXPECT_EQ(s.scene(), blobs_only);
  s.apply(op::Undo{});  // the contour stroke
  s.apply(op::Undo{});  // the mode switch
  EXPECT_EQ(s.scene(), blobs_only);
  s.apply(op::Redo{});
  s.apply(op::Redo{});
  s.apply(op::Redo{});
  EXPECT_EQ(s.scene().size(), 2u);
  s.apply(op::ModeOp{Mode::curves});  // the third system keeps both
  EXPECT_EQ(s.mode(), Mode::curves);
  EXPECT_EQ(s.scene().size(), 2u);
}

// Dragging a hidden control point (seed §3.8): the bean's hidden contour runs from its tee through
// the hidden cusp (piece 1, label 2) and on to its cusp (piece 2, label 1).
TEST(ContourOperations, AMovedControlPointReshapesTheSurface) {
  Session s = contour_session();
  s.apply(op::ContourStroke{sketch("bean").strokes[0]});
  const PartId id = s.apply(op::Complete{}).created[0];
  const FiguralCompletion f = complete_figure(sketch("bean"));
  const Eigen::Vector2d control = f.configurations[0].hidden[0].pieces[1].p[1];
  const Mesh before = s.scene().part(id).mesh();
  s.apply(op::MoveControlPoint{id, {0, 1, 1, control + Eigen::Vector2d(6, -4)}});
  const Part& p = s.scene().part(id);
  ASSERT_EQ(p.contour()->moves.size(), 1u);
  EXPECT_NE(p.mesh().positions, before.positions);
  const MeshTopology t = mesh_topology(p.mesh());
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_EQ(t.genus, 0);
  // Moved again: the point keeps only its last position.
  s.apply(op::MoveControlPoint{id, {0, 1, 1, control + Eigen::Vector2d(3, -2)}});
  EXPECT_EQ(s.scene().part(id).contour()->moves.size(), 1u);
  EXPECT_EQ(s.scene().part(id).contour()->moves[0].position, control + Eigen::Vector2d(3, -2));
}

// A position that makes the hidden contour cross the outline breaks Rule 4: refused with the
// rule's name, and the part stays as it was (the point snaps back).
TEST(ContourOperations, AControlPointThatBreaksARuleSnapsBack) {
  Session s = contour_session();
  s.apply(op::ContourStroke{sketch("bean").strokes[0]});
  const PartId id = s.apply(op::Complete{}).created[0];
  const Scene before = s.scene();
  try {
    s.apply(op::MoveControlPoint{id, {0, 0, 1, {560, 100}}});
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("rule 4"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.scene(), before);
  EXPECT_THROW(s.apply(op::MoveControlPoint{id, {3, 0, 1, {600, 300}}}), InvalidInput);  // no such contour
}

// A surface that fails its checks (here: sheets left out of order by an inflation told to allow
// it) is refused with the reason; the scene, the drawing in progress and the log stay as they were.
TEST(ContourOperations, AFailedSurfaceIsRefusedAndNothingChanges) {
  SessionOptions o;
  o.canvas = sketch("bean").canvas;
  o.contour.energy.layer_step = -1;
  o.contour.energy.min_gap = -0.5;
  Session s(o);
  s.apply(op::ModeOp{Mode::contour});
  s.apply(op::ContourStroke{sketch("bean").strokes[0]});
  const std::size_t log = s.log().size();
  EXPECT_THAT([&] { s.apply(op::Complete{}); },
              testing::ThrowsMessage<NumericalFailure>(testing::HasSubstr("pairs of sheets are out of order")));
  EXPECT_EQ(s.scene().size(), 0u);
  EXPECT_EQ(s.contour_strokes().size(), 1u);
  EXPECT_EQ(s.log().size(), log);
}

// A loop drawn in two pieces: the second says it continues the first and closes the loop.
TEST(ContourOperations, APieceThatContinuesAnotherSaysSo) {
  Session s = contour_session();
  const Stroke circle = circle_stroke(500, 400, 150, 180);
  Stroke first, second;
  for (int i = 0; i <= 180; ++i) {
    StrokePoint p = circle.points[static_cast<std::size_t>(180 - i)];  // counter-clockwise on screen
    (i <= 88 ? first : second).points.push_back(p);
  }
  EXPECT_EQ(s.apply(op::ContourStroke{first}).message.find("continues"), std::string::npos);
  const OperationResult r = s.apply(op::ContourStroke{second});
  EXPECT_THAT(r.message, testing::HasSubstr("stroke 1 continues stroke 0; closed strokes 0+1; 0 tees, 0 cusps"));
}

}  // namespace
}  // namespace inkshape::core
