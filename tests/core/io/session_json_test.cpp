#include "inkshape/core/io/session_json.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/scene/blob_parts.h"
#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"
#include "core/mesh_angles.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

TEST(SessionJson, SaveLoadReplayGivesTheSameMeshes) {
  Session s = session_of("animal_blobs");
  s.apply(op::Translate{2, 10, 0, false, {0, 0}});
  s.apply(op::Translate{2, 0, 30, true, {330, 520}});
  s.apply(op::Symmetrize{1});
  s.apply(op::Delete{3});
  s.apply(op::Undo{});
  s.apply(op::Rotate{4, Eigen::Vector3d(0, 0, 1), 20, Pivot::centre_of_mass});
  const std::string text = to_session_json(s.options().canvas, s.log());
  const SessionDocument doc = parse_session_json(text);
  EXPECT_EQ(doc.operations.size(), s.log().size());
  const Session replayed = replay_session(doc);
  EXPECT_EQ(replayed.scene(), s.scene());
  // And writing the replay's log again gives the same document.
  EXPECT_EQ(to_session_json(replayed.options().canvas, replayed.log()), text);
}

// The bundled sessions replay to blob meshes that pass the display mesh's checks
// (docs/implicit_surfaces.md §4): closed manifolds of well-shaped triangles within 0.25 px of
// their implicit surfaces.
TEST(SessionJson, BundledSessionsReplayToWellShapedMeshesOnTheirSurfaces) {
  for (const char* name : {"sessions/animal_session.json", "sessions/lizard_tail.json"}) {
    const Session s = replay_session(parse_session_json(test::read_file(name)));
    const double px = 1.0 / s.view().pixels_per_unit();
    std::size_t blobs = 0;
    for (const PartId id : s.scene().ids()) {
      if (!s.scene().part(id).blob()) continue;
      ++blobs;
      const Blob b = world_blob(s.scene(), id);
      const MeshTopology t = mesh_topology(b.mesh);
      EXPECT_TRUE(t.closed && t.manifold && t.oriented) << name << " part " << id;
      EXPECT_LE(share_with_angle_under(b.mesh, 20), 0.01) << name << " part " << id;
      EXPECT_EQ(share_with_angle_under(b.mesh, 5), 0.0) << name << " part " << id;
      double worst = 0;
      for (const Eigen::Vector3d& p : b.mesh.positions) {
        Eigen::Vector3d g;
        worst = std::max(worst, std::abs(b.surface.value_and_gradient(p, g)) / g.norm());
      }
      EXPECT_LE(worst, 0.25 * px) << name << " part " << id;
    }
    EXPECT_GT(blobs, 0u) << name;
  }
}

// Contour mode in a session (seed ch. 3): the mode switch, the drawing's strokes, the completion and
// the choice of alternative replay to the same scene, blobs and contour surfaces together.
TEST(SessionJson, ContourOperationsReplayToTheSameScene) {
  SessionOptions o;
  o.canvas = sketch("bean").canvas;
  Session s(o);
  s.apply(op::StrokeOp{circle_stroke(150, 150, 60)});
  s.apply(op::ModeOp{Mode::contour});
  s.apply(op::ContourStroke{sketch("bean").strokes[0]});
  s.apply(op::Complete{0});
  s.apply(op::Translate{kNoPart, 15, 5, false, {0, 0}});
  s.apply(op::ChooseAlternative{2, 0});
  const Eigen::Vector2d control = complete_figure(sketch("bean")).configurations[0].hidden[0].pieces[1].p[1];
  s.apply(op::MoveControlPoint{2, {0, 1, 1, control + Eigen::Vector2d(6, -4)}});
  s.apply(op::ModeOp{Mode::blobs});
  const std::string text = to_session_json(s.options().canvas, s.log());
  EXPECT_NE(text.find("\"contour_stroke\""), std::string::npos);
  const SessionDocument doc = parse_session_json(text);
  ASSERT_EQ(doc.operations.size(), s.log().size());
  EXPECT_TRUE(std::holds_alternative<op::ChooseAlternative>(doc.operations[5]));
  const Session replayed = replay_session(doc);
  EXPECT_EQ(replayed.scene(), s.scene());
  EXPECT_EQ(to_session_json(replayed.options().canvas, replayed.log()), text);
}

// seed ch. 5: a curve drawn, redrawn from a perspective view with the seed's matching, sectioned
// and made a cylinder; the document round-trips and replays to the same scene.
TEST(SessionJson, CurveOperationsReplayToTheSameScene) {
  Session s;
  s.apply(op::ModeOp{Mode::curves});
  Stroke backbone;
  for (int i = 0; i <= 40; ++i) backbone.points.push_back({300.0 + 10 * i, 380.0 + 30 * std::sin(i / 8.0), 0.5, 0});
  s.apply(op::CurveStroke{backbone});
  op::ViewOp side;
  side.rotation = Eigen::AngleAxisd(M_PI / 2.5, Eigen::Vector3d::UnitY()).toRotationMatrix();
  side.projection = Projection::perspective;
  side.eye_distance = 18;
  s.apply(side);
  Stroke redraw;
  for (int i = 0; i <= 40; ++i) redraw.points.push_back({470.0 + 3 * i, 300.0 + 4 * i, 0.5, 0});
  s.apply(op::Redraw{kNoPart, redraw, RedrawMatching::seed});
  s.apply(op::ViewOp{});
  s.apply(op::MovePoint{1, 5, 8, {400, 350}});
  s.apply(op::TranslateCurve{1, 3, {320, 380}});
  s.apply(op::Shear{1, 12, {420, 300}});
  s.apply(side);
  Stroke ring;
  const Eigen::Vector3d start = s.scene().world_transform(1) * s.scene().part(1).curve()->points[20];
  const Eigen::Vector3d at = Camera{s.view(), side.projection, side.eye_distance}.project(start);
  for (int k = 0; k < 24; ++k)
    ring.points.push_back({at.x() + 30 * std::cos(k * M_PI / 12), at.y() + 30 * std::sin(k * M_PI / 12), 0, 0});
  s.apply(op::CrossSectionOp{1, 20, ring});
  s.apply(op::Cylinder{1, 0.2, 0.5});
  const std::string text = to_session_json(s.options().canvas, s.log());
  EXPECT_NE(text.find("\"perspective\""), std::string::npos);
  EXPECT_NE(text.find("\"matching\": \"seed\""), std::string::npos);
  const SessionDocument doc = parse_session_json(text);
  ASSERT_EQ(doc.operations.size(), s.log().size());
  const Session replayed = replay_session(doc);
  EXPECT_EQ(replayed.scene(), s.scene());
  EXPECT_EQ(to_session_json(replayed.options().canvas, replayed.log()), text);
}

TEST(SessionJson, ASketchIsASessionOfStrokes) {
  const SessionDocument doc = parse_session_json(test::read_file("sketches/two_blobs.json"));
  EXPECT_EQ(doc.sketch.strokes.size(), 2u);
  EXPECT_TRUE(doc.operations.empty());
  EXPECT_EQ(replay_session(doc).scene().size(), 2u);
}

TEST(SessionJson, BadDocumentsNameTheOperation) {
  auto error = [](const std::string& text) {
    try {
      replay_session(parse_session_json(text));
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(
      error("{\"inkshape\":\"session/1\",\"operations\":[{\"op\":\"fly\"}]}").find("operations[0]: unknown operation"),
      std::string::npos);
  EXPECT_NE(error("{\"inkshape\":\"session/1\",\"operations\":[{\"op\":\"undo\"}]}").find("nothing to undo"),
            std::string::npos);
  EXPECT_NE(error("{\"inkshape\":\"session/1\",\"operations\":[{\"op\":\"mode\",\"mode\":\"sideways\"}]}")
                .find("operations[0].mode: expected blobs, contour or curves"),
            std::string::npos);
  EXPECT_NE(error("{\"inkshape\":\"session/1\",\"operations\":[{\"op\":\"complete\"}]}")
                .find("operations[0] (complete): nothing is drawn"),
            std::string::npos);
  EXPECT_NE(error("{\"inkshape\":\"session/1\",\"operations\":[{\"op\":\"complete\",\"alternative\":0}]}")
                .find("alternative: expected 1, 2"),
            std::string::npos);
  EXPECT_NE(error("{\"inkshape\":\"session/1\",\"operations\":[{\"op\":\"merge\",\"parts\":[1,2]}]}")
                .find("operations[0] (merge)"),
            std::string::npos);
  EXPECT_NE(
      error("{\"inkshape\":\"session/1\",\"operations\":[{\"op\":\"view\",\"rotation\":[[2,0,0],[0,1,0],[0,0,1]]}]}")
          .find("not a rotation"),
      std::string::npos);
  EXPECT_NE(error("{\"inkshape\":\"session/1\",\"operations\":[{\"op\":\"cross_section\",\"point\":0}]}")
                .find("operations[0].point: expected the curve point's number, from 1"),
            std::string::npos);
  EXPECT_NE(error("{\"inkshape\":\"session/1\",\"operations\":[{\"op\":\"view\",\"projection\":\"fisheye\"}]}")
                .find("expected orthographic or perspective"),
            std::string::npos);
  EXPECT_NE(error("[1,2]").find("JSON object"), std::string::npos);
  EXPECT_NE(error("{\"inkshape\":\"other\"}").find("session/1"), std::string::npos);
}

}  // namespace
}  // namespace inkshape::core
