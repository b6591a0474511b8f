#include "inkshape/core/contour/contour_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "inkshape/core/completion/huffman_validator.h"
#include "inkshape/core/contour/self_intersections.h"
#include "inkshape/core/geometry/contour_generator.h"
#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/geometry/silhouette.h"
#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"
#include "contour_drawings.h"
#include "hand_drawn.h"
#include "mesh_angles.h"
#include "visible_contours.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;
using namespace test_oracle;

// The drawing filled: pixels inside the completed drawing's oriented contours (its winding number),
// computed from the labeled drawing, not from the surface.
Silhouette filled_drawing(const LabeledDrawing& d, const Canvas& canvas) {
  Silhouette s;
  s.width = canvas.width;
  s.height = canvas.height;
  s.covered.assign(static_cast<std::size_t>(s.width) * s.height, 0);
  s.x0 = s.width, s.y0 = s.height;
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto& e : d.edges)
    for (const auto& p : e.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  for (int y = std::max(0, int(lo.y())); y <= std::min(s.height - 1, int(hi.y()) + 1); ++y)
    for (int x = std::max(0, int(lo.x())); x <= std::min(s.width - 1, int(hi.x()) + 1); ++x)
      if (sheets_at(d, {x + 0.5, y + 0.5}) > 0) {
        s.covered[static_cast<std::size_t>(y) * s.width + x] = 1;
        s.x0 = std::min(s.x0, x), s.y0 = std::min(s.y0, y), s.x1 = std::max(s.x1, x), s.y1 = std::max(s.y1, y);
      }
  return s;
}

struct Expected {
  int genus, components;
};

Eigen::Vector2d to_canvas(const Eigen::Vector3d& w, const Canvas& c) {
  const double s = c.width / 6.0;
  return {c.width / 2.0 + w.x() * s, c.height / 2.0 - w.y() * s};
}

// Whether a triangle of the mesh lies above p seen from +z (a ray toward the eye; inclusive of the
// triangles' edges, where a hidden fold lies under the sheets in front of it).
bool hidden_from_eye(const Mesh& m, const Eigen::Vector3d& p) {
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.positions[t[0]];
    const Eigen::Vector3d& b = m.positions[t[1]];
    const Eigen::Vector3d& c = m.positions[t[2]];
    const double den = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (den == 0) continue;
    const double u = ((p.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (p.y() - a.y())) / den;
    const double v = ((b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y())) / den;
    if (u < -1e-9 || v < -1e-9 || u + v > 1 + 1e-9) continue;
    if (a.z() + u * (b.z() - a.z()) + v * (c.z() - a.z()) > p.z() + 1e-3) return true;
  }
  return false;
}

// The mesh's own contour generator seen from +z, keeping the points no triangle hides (a ray
// toward the eye), in canvas pixels.
std::vector<Eigen::Vector2d> visible_contour(const Mesh& m, const Canvas& canvas) {
  std::vector<Eigen::Vector2d> out;
  for (const SilhouettePoint& sp : contour_generator(m, View{})) {
    const Eigen::Vector3d& p = sp.position;
    if (!hidden_from_eye(m, p)) out.push_back(to_canvas(p, canvas));
  }
  return out;
}

// The mesh's contour generator from its faces: the edges between a triangle facing the eye and one
// facing away, sampled at their ends and middles, kept where no triangle hides them.
std::vector<Eigen::Vector2d> visible_face_contour(const Mesh& m, const Canvas& canvas) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<double>> facing;
  for (const auto& t : m.triangles) {
    const double nz = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).z();
    for (int c = 0; c < 3; ++c) facing[{std::min(t[c], t[(c + 1) % 3]), std::max(t[c], t[(c + 1) % 3])}].push_back(nz);
  }
  std::vector<Eigen::Vector3d> points;
  for (const auto& [e, nz] : facing)
    if (nz.size() == 2 && nz[0] * nz[1] < 0)
      for (double u : {0.0, 0.5, 1.0}) points.push_back((1 - u) * m.positions[e.first] + u * m.positions[e.second]);
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector3d& p : points) {
    if (!hidden_from_eye(m, p)) out.push_back(to_canvas(p, canvas));
  }
  return out;
}

double distance_to_strokes(const Eigen::Vector2d& p, const Sketch& sketch) {
  double best = 1e300;
  for (const Stroke& st : sketch.strokes)
    for (std::size_t i = 1; i < st.points.size(); ++i) {
      const Eigen::Vector2d a(st.points[i - 1].x, st.points[i - 1].y), b(st.points[i].x, st.points[i].y);
      const Eigen::Vector2d ab = b - a;
      const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      best = std::min(best, (a + t * ab - p).norm());
    }
  return best;
}

double drawing_diagonal(const Sketch& sketch) {
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const Stroke& st : sketch.strokes)
    for (const auto& q : st.points)
      lo = lo.cwiseMin(Eigen::Vector2d(q.x, q.y)), hi = hi.cwiseMax(Eigen::Vector2d(q.x, q.y));
  return (hi - lo).norm();
}

// The largest disc inside the filled drawing: half its "width" where it is widest (a 3-4 chamfer
// distance transform of the mask), in pixels.
double inscribed_radius(const Silhouette& s) {
  const int w = s.width, h = s.height;
  std::vector<int> d(static_cast<std::size_t>(w) * h);
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = s.covered[i] ? 1 << 28 : 0;
  auto at = [&](int x, int y) -> int& { return d[static_cast<std::size_t>(y) * w + x]; };
  for (int y = 1; y < h; ++y)
    for (int x = 1; x + 1 < w; ++x)
      at(x, y) = std::min({at(x, y), at(x - 1, y) + 3, at(x, y - 1) + 3, at(x - 1, y - 1) + 4, at(x + 1, y - 1) + 4});
  int best = 0;
  for (int y = h - 2; y >= 0; --y)
    for (int x = w - 2; x >= 1; --x) {
      at(x, y) = std::min({at(x, y), at(x + 1, y) + 3, at(x, y + 1) + 3, at(x + 1, y + 1) + 4, at(x - 1, y + 1) + 4});
      best = std::max(best, at(x, y));
    }
  return best / 3.0;
}

// The checks on one drawing (see the test names below).
ContourSurface check_surface(const Sketch& sketch, Expected expected, const ContourSurfaceOptions& options = {}) {
  const ContourSurface s = build_contour_surface(sketch, options);
  const MeshTopology top = mesh_topology(s.mesh);
  EXPECT_TRUE(top.closed);
  EXPECT_TRUE(top.manifold);
  EXPECT_TRUE(top.oriented);
  EXPECT_EQ(top.degenerate_triangles, 0u);
  EXPECT_EQ(top.genus, expected.genus);
  EXPECT_EQ(top.components, expected.components);
  EXPECT_GT(mesh_volume(s.mesh), 0);
  EXPECT_EQ(s.order_violations, 0u);
  EXPECT_EQ(count_self_intersections(s.mesh), 0u);
  const Silhouette drawn = filled_drawing(s.completion.configurations[0].drawing, sketch.canvas);
  const Silhouette seen = rasterize_silhouette(s.mesh, View{});
  EXPECT_GE(intersection_over_union(drawn, seen), 0.97);
  EXPECT_LE(share_with_angle_under(s.mesh, 5), 0.01);  // slivers in 3D
  const auto [lo, hi] = s.mesh.bounds();
  EXPECT_GE((hi.z() - lo.z()) * sketch.canvas.width / 6.0, inscribed_radius(drawn));  // not flat
  const std::vector<Eigen::Vector2d> contour = visible_contour(s.mesh, sketch.canvas);
  double sum = 0;
  for (const auto& p : contour) sum += distance_to_strokes(p, sketch);
  EXPECT_FALSE(contour.empty());
  EXPECT_LE(sum / static_cast<double>(std::max<std::size_t>(contour.size(), 1)), 0.01 * drawing_diagonal(sketch));
  return s;
}

TEST(ContourSurface, CorpusDrawingsBecomeClosedSurfacesOfTheirGenus) {
  const std::vector<std::pair<std::string, Expected>> cases = {
      {"circle", {0, 1}}, {"cigar", {0, 1}}, {"torus", {1, 1}}, {"two_blobs", {0, 2}}, {"bean", {0, 1}}};
  for (const auto& [name, expected] : cases) {
    SCOPED_TRACE(name);
    check_surface(sketch(name), expected);
  }
}

// Drawings of known surfaces (the oracle of tests/core/visible_contours.h): tori tilted until
// their hole shows two cusps and two tees, beans seen obliquely, two bodies, a body with a leg
// behind it. Each becomes a surface of the true genus and component count.
TEST(ContourSurface, OracleDrawingsBecomeSurfacesOfTheTrueTopology) {
  struct Case {
    std::string name;
    std::vector<SurfaceMesh> meshes;
    Expected expected;
  };
  const std::vector<Case> cases = {
      {"ellipsoid", {transformed(ellipsoid(2.0, 1.0, 0.8), rotation_z(20) * rotation_x(30), {0, 0, 0})}, {0, 1}},
      {"torus_0", {transformed(torus(1.5, 0.55), rotation_x(0), {0, 0, 0})}, {1, 1}},
      // Nearly edge-on the hole is hidden: the drawing shows one fold between two cusps, which the
      // completion closes cusp to cusp (seed Figure 3.22), a sphere folded over, not a torus.
      {"torus_78", {transformed(torus(1.5, 0.55), rotation_x(78), {0, 0, 0})}, {0, 1}},
      {"torus_66", {transformed(torus(1.5, 0.55), rotation_x(66), {0, 0, 0})}, {1, 1}},
      {"bean", {transformed(bean(1.5, 0.5, 0.9), rotation_x(60) * rotation_y(-60), {0, 0, 0})}, {0, 1}},
      {"bean_mirrored", {transformed(bean(1.5, 0.5, 0.9), rotation_x(50) * rotation_y(60), {0, 0, 0})}, {0, 1}},
      {"bean_bigger", {transformed(bean(1.95, 0.65, 1.56), rotation_x(70) * rotation_y(-60), {0, 0, 0})}, {0, 1}},
      {"two_ellipsoids",
       {transformed(ellipsoid(1.2, 0.8, 0.8), Eigen::Matrix3d::Identity(), {-0.6, 0, 1.0}),
        transformed(ellipsoid(1.3, 0.9, 0.7), Eigen::Matrix3d::Identity(), {0.9, 0.3, -1.0})},
       {0, 2}},
      {"body_with_leg",
       {transformed(ellipsoid(1.8, 0.8, 0.8), Eigen::Matrix3d::Identity(), {0, 0.4, 0}),
        transformed(ellipsoid(0.3, 0.9, 0.3), rotation_z(10), {0.9, -0.6, -0.3})},
       {0, 2}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const OracleDrawing d = visible_contours(c.meshes);
    ASSERT_EQ(d.degenerate, "");
    try {
      const ContourSurface s = check_surface(d.sketch, c.expected);
      EXPECT_EQ(s.completion.junctions.tees(), static_cast<std::size_t>(d.tees));
      EXPECT_EQ(s.completion.junctions.cusps(), static_cast<std::size_t>(d.cusps));
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

// The bean's visible contour has a cusp where the drawing has one: the mesh's own contour, seen
// from the front, reaches the drawn cusp and turns hidden there (its hidden branch is not seen).
TEST(ContourSurface, TheBeansVisibleContourEndsInTheDrawnCusp) {
  const ContourSurface s = build_contour_surface(sketch("bean"));
  const LabeledDrawing& d = s.completion.configurations[0].drawing;
  const std::vector<Eigen::Vector2d> seen = visible_face_contour(s.mesh, sketch("bean").canvas);
  for (std::size_t v = 0; v < d.vertices.size(); ++v) {
    if (d.vertices[v].kind != VertexKind::visible_cusp) continue;
    const Eigen::Vector2d cusp = d.vertices[v].position;
    double nearest = 1e9;
    for (const auto& p : seen) nearest = std::min(nearest, (p - cusp).norm());
    EXPECT_LE(nearest, 4.0);
    for (const DrawingEdge& e : d.edges) {
      if (!e.hidden || e.from != static_cast<int>(v)) continue;
      for (const Eigen::Vector2d& h : e.points) {
        const double from_cusp = (h - cusp).norm();
        if (from_cusp < 15 || from_cusp > 40) continue;
        double closest = 1e9;
        for (const auto& p : seen) closest = std::min(closest, (p - h).norm());
        // Away from the visible branch it hugs, the hidden branch is not part of the seen contour.
        double to_visible = 1e9;
        for (const Stroke& st : sketch("bean").strokes)
          for (const auto& q : st.points) to_visible = std::min(to_visible, (Eigen::Vector2d(q.x, q.y) - h).norm());
        if (to_visible > 6) {
          EXPECT_GT(closest, 3.0) << "hidden branch seen at " << h.transpose();
        }
      }
    }
  }
}

// Sweeps of views (as the completion's own oracle test): every generic view of the bean, the torus
// tilting towards edge-on, two bodies and a body with a leg turning about becomes a closed,
// ordered, self-intersection-free surface with the true number of components.
TEST(ContourSurface, OracleSweepsOfViews) {
  struct Sweep {
    std::string name;
    std::vector<SurfaceMesh> meshes;
    int components;
  };
  std::vector<Sweep> views;
  for (double rx : {50.0, 70.0})
    for (double ry : {-60.0, -45.0, 45.0, 60.0})
      views.push_back({"bean rx " + std::to_string(rx) + " ry " + std::to_string(ry),
                       {transformed(bean(1.5, 0.5, 0.9), rotation_x(rx) * rotation_y(ry), {0, 0, 0})},
                       1});
  for (double tilt = 50; tilt <= 74; tilt += 8)
    views.push_back(
        {"torus tilt " + std::to_string(tilt), {transformed(torus(1.5, 0.55), rotation_x(tilt), {0, 0, 0})}, 1});
  for (double ry : {-40.0, 40.0}) {
    const Eigen::Matrix3d r = rotation_x(20) * rotation_y(ry);
    views.push_back({"two ellipsoids ry " + std::to_string(ry),
                     {transformed(ellipsoid(1.2, 0.8, 0.8), r, r * Eigen::Vector3d(-0.6, 0, 1.0)),
                      transformed(ellipsoid(1.3, 0.9, 0.7), r, r * Eigen::Vector3d(0.9, 0.3, -1.0))},
                     2});
    views.push_back({"body with leg ry " + std::to_string(ry),
                     {transformed(ellipsoid(1.8, 0.8, 0.8), r, r * Eigen::Vector3d(0, 0.4, 0)),
                      transformed(ellipsoid(0.3, 0.9, 0.3), r * rotation_z(10), r * Eigen::Vector3d(0.9, -0.6, -0.3))},
                     2});
  }
  int generic = 0;
  for (const Sweep& v : views) {
    SCOPED_TRACE(v.name);
    const OracleDrawing d = visible_contours(v.meshes);
    if (!d.degenerate.empty()) continue;
    ++generic;
    try {
      const ContourSurface s = build_contour_surface(d.sketch);
      const MeshTopology top = mesh_topology(s.mesh);
      EXPECT_TRUE(top.closed && top.manifold && top.oriented);
      EXPECT_EQ(top.components, v.components);
      EXPECT_EQ(s.order_violations, 0u);
      EXPECT_EQ(count_self_intersections(s.mesh), 0u);
      EXPECT_GE(intersection_over_union(filled_drawing(s.completion.configurations[0].drawing, d.sketch.canvas),
                                        rasterize_silhouette(s.mesh, View{})),
                0.97);
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GE(generic, 10);
}

// Drawings as a hand draws them (tests/core/hand_drawn.h) become the surface the exact drawing
// becomes: closed, oriented, manifold, of its genus and components, ordered, free of
// self-intersections (CGAL), and seen from the front within IoU 0.95 of the exact drawing's surface.
TEST(ContourSurface, HandDrawnVariantsBecomeTheExactDrawingsSurface) {
  for (const ContourDrawing& d : named_contour_drawings()) {
    const Silhouette exact = rasterize_silhouette(build_contour_surface(d.sketch).mesh, View{});
    for (unsigned seed = 1; seed <= 5; ++seed) {
      SCOPED_TRACE(d.name + " seed " + std::to_string(seed));
      try {
        const ContourSurface s = build_contour_surface(test_hand::hand_drawn(d.sketch, seed));
        const MeshTopology top = mesh_topology(s.mesh);
        EXPECT_TRUE(top.closed && top.manifold && top.oriented);
        EXPECT_EQ(top.genus, d.genus);
        EXPECT_EQ(top.components, d.components);
        EXPECT_EQ(s.order_violations, 0u);
        EXPECT_EQ(count_self_intersections(s.mesh), 0u);
        EXPECT_GE(intersection_over_union(exact, rasterize_silhouette(s.mesh, View{})), 0.95);
      } catch (const std::exception& e) {
        ADD_FAILURE() << e.what();
      }
    }
  }
}

// A surface that failed is an error naming its reason, never a result (docs/contour_surfaces.md §5):
// sheets left out of order (an inflation told to allow it), a relaxation that diverged, an
// embedding that did not converge.
TEST(ContourSurface, AFailedSurfaceIsAnErrorThatNamesItsReason) {
  ContourSurfaceOptions unordered;
  unordered.energy.layer_step = -1;
  unordered.energy.min_gap = -0.5;
  EXPECT_THAT([&] { build_contour_surface(sketch("bean"), unordered); },
              testing::ThrowsMessage<NumericalFailure>(testing::HasSubstr("pairs of sheets are out of order")));
  ContourSurfaceOptions diverging;
  diverging.inflation = ContourInflation::mass_spring;
  diverging.mass_spring.pressure = std::nan("");
  EXPECT_THAT([&] { build_contour_surface(sketch("bean"), diverging); },
              testing::ThrowsMessage<NumericalFailure>(testing::HasSubstr("the relaxation diverged")));
  ContourSurfaceOptions unconverged;
  unconverged.embedding.max_newton_steps = 2;
  EXPECT_THAT([&] { build_contour_surface(visible_contours({transformed(torus(1.5, 0.55), rotation_x(66), {0, 0, 0})}).sketch, unconverged); },
              testing::ThrowsMessage<NumericalFailure>(testing::HasSubstr("Newton's method did not converge")));
}

// The labeled drawing's entry point checks what it is handed: a point that is not a number, a
// vertex that does not exist.
TEST(ContourSurface, AnInconsistentLabeledDrawingIsInvalidInput) {
  LabeledDrawing d = complete_figure(sketch("bean")).configurations.at(0).drawing;
  LabeledDrawing nan = d;
  nan.edges[0].points[1].x() = std::nan("");
  EXPECT_THAT([&] { surface_from_labeled_drawing(nan, Canvas{}); },
              testing::ThrowsMessage<InvalidInput>(testing::HasSubstr("edge 0 has a point that is not finite")));
  LabeledDrawing missing = d;
  missing.edges[1].to = 99;
  EXPECT_THAT([&] { surface_from_labeled_drawing(missing, Canvas{}); },
              testing::ThrowsMessage<InvalidInput>(testing::HasSubstr("edge 1 names a vertex or an edge that does not exist")));
  LabeledDrawing moved = d;
  moved.vertices[0].position.y() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(surface_from_labeled_drawing(moved, Canvas{}), InvalidInput);
}

// A drawing 100,000 px across is refused before anything is built; one of 10^6 points on the
// canvas is resampled and becomes its surface; a labeled drawing 100,000 px across (past the
// cleanup) gets a coarser triangulation, not 10^8 triangles.
TEST(ContourSurface, HugeDrawingsAreRefusedOrBounded) {
  Sketch huge;
  huge.strokes = {circle_stroke(50000, 50000, 50000, 720)};
  std::reverse(huge.strokes[0].points.begin(), huge.strokes[0].points.end());
  EXPECT_THAT([&] { build_contour_surface(huge); },
              testing::ThrowsMessage<InvalidInput>(testing::HasSubstr("px can be completed")));
  Sketch dense;
  dense.strokes = {circle_stroke(512, 384, 200, 1000000)};
  std::reverse(dense.strokes[0].points.begin(), dense.strokes[0].points.end());
  const ContourSurface s = build_contour_surface(dense);
  EXPECT_LT(s.mesh.triangles.size(), 100000u);
  const LabeledDrawing big = label_drawing(find_junctions(huge), {});  // one loop, nothing to complete
  const PlanarTriangulation t = triangulate_drawing(big);
  EXPECT_LT(t.triangles.size(), 400000u);
}

}  // namespace
}  // namespace inkshape::core
