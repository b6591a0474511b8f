#include "inkshape/core/contour/sheet_crossings.h"

#include <gtest/gtest.h>

#include "inkshape/core/contour/contour_surface.h"
#include "inkshape/core/contour/self_intersections.h"

#include "contour_drawings.h"

namespace inkshape::core {
namespace {

using V = Eigen::Vector3d;

// Two sheets over the planar triangle (0,0) (1,0) (0,1), at the depths given per corner.
Mesh two_sheets(const std::array<double, 3>& upper, const std::array<double, 3>& lower) {
  Mesh m;
  const std::array<Eigen::Vector2d, 3> xy{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)};
  for (int k = 0; k < 3; ++k) m.positions.emplace_back(xy[k].x(), xy[k].y(), upper[k]);
  for (int k = 0; k < 3; ++k) m.positions.emplace_back(xy[k].x(), xy[k].y(), lower[k]);
  m.triangles = {{0, 1, 2}, {3, 5, 4}};
  return m;
}

TEST(SheetCrossings, OrderedSheetsDoNotCrossAndTiltedOnesDo) {
  EXPECT_EQ(count_sheet_crossings(two_sheets({1, 1, 1}, {0, 0, 0})), 0u);
  EXPECT_EQ(count_sheet_crossings(two_sheets({1, 2, 1}, {0, 1.5, 0.5})), 0u);
  // Crossing inside, the triangles and two pairs of their edges cross; touching at a corner, the
  // triangles, two pairs of edges and the corner's two vertices touch.
  EXPECT_EQ(count_sheet_crossings(two_sheets({1, 0, 1}, {0, 1, 0})), 3u);
  EXPECT_EQ(count_sheet_crossings(two_sheets({1, 0, 1}, {0, 0, 0})), 4u);
  // CGAL agrees on all of them.
  EXPECT_EQ(count_self_intersections(two_sheets({1, 2, 1}, {0, 1.5, 0.5})), 0u);
  EXPECT_EQ(count_self_intersections(two_sheets({1, 0, 1}, {0, 1, 0})), 1u);
}

// Sheets glued at a fold share its vertices: the shared corners do not count, the others must be
// strictly ordered.
TEST(SheetCrossings, SharedVerticesOfAFoldAreNotCrossings) {
  Mesh m = two_sheets({1, 1, 1}, {0, 0, 0});
  m.triangles[1] = {0, 5, 4};  // the lower sheet shares the upper one's first corner
  EXPECT_EQ(count_sheet_crossings(m), 0u);
  m.triangles[1] = {0, 1, 2};  // the same triangle twice
  EXPECT_EQ(count_sheet_crossings(m), 1u);
}

// Neighbouring planar triangles meet only over their shared edge: two sheets over it that swap
// depth along it cross there.
TEST(SheetCrossings, EdgesOverOnePlanarEdgeMustKeepTheirOrder) {
  Mesh m;
  m.positions = {V(0, 0, 1), V(1, 0, 0), V(0, 1, 0),     // a sheet over the first triangle
                 V(1, 0, 1), V(0, 1, -0.5), V(1, 1, 1)};  // one over its neighbour, (1,0)-(0,1) shared
  m.triangles = {{0, 1, 2}, {3, 5, 4}};
  EXPECT_EQ(count_sheet_crossings(m), 1u);  // over (1,0) the second is above the first, over (0,1) below
  m.positions[4].z() = 0.5;
  EXPECT_EQ(count_sheet_crossings(m), 0u);
}

// On real surfaces the check agrees with CGAL's: none on every contour drawing's surface.
TEST(SheetCrossings, NoneOnTheContourSurfaces) {
  for (const auto& d : test_fixtures::named_contour_drawings()) {
    SCOPED_TRACE(d.name);
    ContourSurfaceOptions o;
    const ContourSurface s = build_contour_surface(d.sketch, o);
    EXPECT_EQ(count_sheet_crossings(s.mesh), 0u);
  }
}

}  // namespace
}  // namespace inkshape::core
