#include <gtest/gtest.h>

#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/scene/blob_parts.h"
#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// The silhouette as a polyline with sub-pixel accuracy: in each triangle where the normal turns
// from facing the eye to facing away, the segment where n . eye = 0 (linear in the triangle),
// projected to the canvas.
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> silhouette_segments(const Mesh& m, const View& view) {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> out;
  const Eigen::Vector3d eye = view.toward_eye();
  for (const auto& t : m.triangles) {
    std::vector<Eigen::Vector2d> ends;
    for (int k = 0; k < 3; ++k) {
      const auto a = t[k], b = t[(k + 1) % 3];
      const double da = m.normals[a].dot(eye), db = m.normals[b].dot(eye);
      if ((da < 0) == (db < 0)) continue;
      const Eigen::Vector3d p = m.positions[a] + da / (da - db) * (m.positions[b] - m.positions[a]);
      ends.push_back(view.world_to_canvas(p).head<2>());
    }
    if (ends.size() == 2) out.emplace_back(ends[0], ends[1]);
  }
  return out;
}

double distance_to(const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& segs, const Eigen::Vector2d& q) {
  double best = 1e9;
  for (const auto& [a, b] : segs) {
    const Eigen::Vector2d ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - q).norm());
  }
  return best;
}

// seed §4.3.4, Figure 4.4: a hump on the top of an ellipse.
TEST(Oversketch, TheSilhouetteMovesToTheStrokeAndFarPointsStay) {
  const View view{};
  Scene scene;
  // Half-pixel movements are measured on meshes whose chords err much less than that.
  BlobOptions fine;
  fine.mesh.chord_error_px = 0.05;
  fine.mesh.min_edge_px = 0.25;
  const PartId id = add_blob(scene, inflate_stroke(ellipse_stroke(512, 400, 260, 110), view, fine), view, "cushion");
  const auto before = silhouette_segments(scene.world_mesh(id), view);
  // A bump 30 px above the top edge (y = 290) between x = 440 and 584.
  Stroke target;
  for (int i = 0; i <= 40; ++i) {
    const double x = 440 + 144.0 * i / 40;
    const double yt = 400 - 110 * std::sqrt(std::max(0.0, 1 - std::pow((x - 512) / 260, 2)));
    target.points.push_back({x, yt - 30 * std::pow(std::sin(M_PI * i / 40), 2)});
  }
  const OversketchReport r = oversketch_part(scene, id, target, view, fine, {});
  EXPECT_GT(r.removed_constraints, 0u);
  const Mesh after_mesh = scene.world_mesh(id);
  EXPECT_TRUE(mesh_topology(after_mesh).closed);
  const auto after = silhouette_segments(after_mesh, view);
  // Within 2 px of the target over its span.
  double worst_on = 0;
  for (const StrokePoint& p : target.points) worst_on = std::max(worst_on, distance_to(after, {p.x, p.y}));
  EXPECT_LT(worst_on, 2.0);
  // Silhouette points farther than tau from the target move less than 0.5 px.
  const double tau_px = OversketchOptions{}.tau * view.pixels_per_unit();
  double worst_far = 0;
  std::size_t far_points = 0;
  for (const auto& [a, b] : before) {
    const Eigen::Vector2d q = 0.5 * (a + b);
    double to_target = 1e9;
    for (const StrokePoint& p : target.points) to_target = std::min(to_target, (q - Eigen::Vector2d(p.x, p.y)).norm());
    if (to_target <= tau_px) continue;
    ++far_points;
    worst_far = std::max(worst_far, distance_to(after, q));
  }
  EXPECT_GT(far_points, 50u);
  EXPECT_LT(worst_far, 0.5 + 1e-9);
  RecordProperty("on_stroke_px", std::to_string(worst_on));
  RecordProperty("far_px", std::to_string(worst_far));
}

TEST(Oversketch, FarFromAnySilhouetteIsRefused) {
  const View view{};
  Scene scene;
  const PartId id = add_blob(scene, inflate_stroke(circle_stroke(512, 400, 100), view, {}), view, "c");
  const Scene before = scene;
  EXPECT_THROW(oversketch_part(scene, id, line_stroke({{100, 100}, {150, 80}, {200, 100}}), view, {}, {}),
               InvalidOperation);
  EXPECT_EQ(scene, before);
}

}  // namespace
}  // namespace inkshape::core
