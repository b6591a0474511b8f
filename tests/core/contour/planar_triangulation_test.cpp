#include "inkshape/core/contour/planar_triangulation.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "inkshape/core/completion/huffman_validator.h"
#include "inkshape/core/contour/contour_surface.h"
#include "inkshape/core/sketch/errors.h"

#include "contour_fixtures.h"
#include "fidelity_measures.h"
#include "mesh_angles.h"
#include "oracle_surfaces.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

double smallest_angle_deg(const PlanarTriangulation& t, const std::array<int, 3>& tri) {
  double best = 180;
  for (int c = 0; c < 3; ++c) {
    const Eigen::Vector2d& p = t.points[tri[c]];
    const Eigen::Vector2d u = t.points[tri[(c + 1) % 3]] - p, w = t.points[tri[(c + 2) % 3]] - p;
    best = std::min(best, std::acos(std::clamp(u.normalized().dot(w.normalized()), -1.0, 1.0)) * 180 / M_PI);
  }
  return best;
}

bool inside_drawing(const LabeledDrawing& d, const PlanarTriangulation& t, const std::array<int, 3>& tri) {
  const Eigen::Vector2d c = (t.points[tri[0]] + t.points[tri[1]] + t.points[tri[2]]) / 3;
  return sheets_at(d, {c.x(), -c.y()}) > 0;
}

TEST(PlanarTriangulation, ChainsRunBetweenTheirVerticesAndTrianglesAreCounterClockwise) {
  for (const LabeledDrawing& d : {labeled("bean"), tilted_torus()}) {
    const PlanarTriangulation t = triangulate_drawing(d);
    ASSERT_EQ(t.edge_chains.size(), d.edges.size());
    for (std::size_t e = 0; e < d.edges.size(); ++e) {
      EXPECT_GE(t.edge_chains[e].size(), 3u);
      EXPECT_EQ(t.edge_chains[e].front(), t.vertex_points[d.edges[e].from]);
      EXPECT_EQ(t.edge_chains[e].back(), t.vertex_points[d.edges[e].to]);
    }
    for (const auto& tri : t.triangles) {
      const Eigen::Vector2d u = t.points[tri[1]] - t.points[tri[0]], w = t.points[tri[2]] - t.points[tri[0]];
      EXPECT_GT(u.x() * w.y() - u.y() * w.x(), 0);
    }
  }
}

// Quality bounds (seed §3.5.2): Delaunay refinement gives 20 degrees away from the drawing's own
// small angles (the zero angle of a cusp's wedge, the chords split after refinement). The rows
// beside the rims are thin on purpose (they are even in 3D) and left out here.
TEST(PlanarTriangulation, TrianglesInsideTheDrawingAreWellShaped) {
  const LabeledDrawing d = labeled("bean");
  PlanarTriangulationOptions o;
  o.fold_rows = {};
  const PlanarTriangulation t = triangulate_drawing(d, o);
  std::size_t inside = 0, poor = 0;
  for (const auto& tri : t.triangles)
    if (inside_drawing(d, t, tri)) {
      ++inside;
      poor += smallest_angle_deg(t, tri) < 15;
    }
  EXPECT_GT(inside, 1000u);
  EXPECT_LT(static_cast<double>(poor), 0.03 * static_cast<double>(inside));
}

// No edge inside the drawing joins two contour points unless it is a contour edge itself: glued
// sheets could otherwise share it (the seed's mid-edge vertices, Figure 3.28).
TEST(PlanarTriangulation, NoChordJoinsTwoContourPoints) {
  const LabeledDrawing d = tilted_torus();
  const PlanarTriangulation t = triangulate_drawing(d);
  std::set<int> on_contour;
  std::set<std::pair<int, int>> contour_edges;
  for (const auto& c : t.edge_chains)
    for (std::size_t j = 0; j < c.size(); ++j) {
      on_contour.insert(c[j]);
      if (j > 0) contour_edges.insert({std::min(c[j - 1], c[j]), std::max(c[j - 1], c[j])});
    }
  for (const auto& tri : t.triangles) {
    if (!inside_drawing(d, t, tri)) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      if (contour_edges.count({std::min(a, b), std::max(a, b)})) continue;
      EXPECT_FALSE(on_contour.count(a) && on_contour.count(b))
          << "chord (" << t.points[a].transpose() << ") - (" << t.points[b].transpose() << ")";
    }
  }
}

// Three samples of a contour in a line (a straight piece of the drawing) leave a flat triangle on
// the side without rows; its chord's midpoint fell within 1e-13 px of the middle sample, a second
// point there, and the sheets over it a vertical triangle bending 97 degrees (bean 60/45 of the
// fidelity sweep, whose contour is the true one's polyline).
TEST(PlanarTriangulation, NoTwoPointsFallTogether) {
  using namespace test_oracle;
  const LabeledDrawing bean = labeled(
      visible_contours({transformed(test_oracle::bean(1.5, 0.5, 0.9), rotation_x(60) * rotation_y(45), {0, 0, 0})}).sketch);
  for (const LabeledDrawing& d : {bean, tilted_torus(), labeled("bean")}) {
    const PlanarTriangulation t = triangulate_drawing(d);
    std::vector<std::size_t> order(t.points.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return t.points[a].x() < t.points[b].x(); });
    const double close = t.spacing_px / 1000;
    std::size_t together = 0;
    for (std::size_t i = 0; i < order.size(); ++i)
      for (std::size_t j = i + 1; j < order.size() && t.points[order[j]].x() - t.points[order[i]].x() < close; ++j)
        together += (t.points[order[i]] - t.points[order[j]]).norm() < close;
    EXPECT_EQ(together, 0u);
  }
}

// Beside a rim (two sheets on the left), rows at spacing / 64 ... spacing / 2: the closest
// points to the outline of a circle are that close.
TEST(PlanarTriangulation, RimsGetRowsOfPointsCloseBeside) {
  const LabeledDrawing d = labeled("circle");
  const PlanarTriangulation t = triangulate_drawing(d);
  std::size_t close = 0;
  for (const Eigen::Vector2d& p : t.points) {
    const double r = (p - Eigen::Vector2d(512, -384)).norm();
    close += r < 200 - 0.5 * t.spacing_px / 64 && r > 200 - 2.0 * t.spacing_px / 64;
  }
  EXPECT_GT(close, 50u);
}

// The outermost row (at the spacing) and the refinement's points beside it: without clearing those
// points (row_clearance) 0.4-0.7 % of the triangles of every smooth drawing had an angle under 5
// degrees in 3D, and without the row the surface bent 20-24 degrees at the ring after the row at
// h/2 (the torus from above: 0.47 % of its edges over 20 degrees, now 0.10 %).
TEST(PlanarTriangulation, TheRowsLeaveNoSliversAndNoRingOfBends) {
  using namespace test_oracle;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  for (const SurfaceMesh& m : {transformed(torus(1.5, 0.55), I, {0, 0, 0}),
                               transformed(ellipsoid(2.2, 0.7, 0.7), rotation_z(-15), {0, 0, 0}),
                               transformed(teardrop(1.8, 0.9), rotation_z(15), {0, 0, 0})}) {
    const ContourSurface s = build_contour_surface(visible_contours({m}).sketch);
    EXPECT_LE(share_with_angle_under(s.mesh, 5), 0.0005);
    EXPECT_LE(fidelity::bending(fidelity::dihedral_angles(s.mesh.positions, s.mesh.triangles)).over_20, 0.0025);
  }
}

TEST(PlanarTriangulation, CrossingContoursAreRefusedWithWhere) {
  LabeledDrawing d;
  for (double cx : {400.0, 520.0}) {
    DrawingEdge e;
    for (int i = 0; i <= 64; ++i)
      e.points.emplace_back(cx + 100 * std::cos(-2 * M_PI * i / 64), 380 + 100 * std::sin(-2 * M_PI * i / 64));
    e.from = e.to = static_cast<int>(d.vertices.size());
    e.next = static_cast<int>(d.edges.size());
    d.vertices.push_back({VertexKind::loop, e.points.front()});
    d.edges.push_back(e);
  }
  try {
    triangulate_drawing(d);
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("crosses or touches another contour at ("), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace inkshape::core
