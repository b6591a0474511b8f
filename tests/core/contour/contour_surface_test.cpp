#include "inkshape/core/contour/contour_surface.h"

#include <gtest/gtest.h>

#include "inkshape/core/completion/huffman_validator.h"
#include "inkshape/core/contour/self_intersections.h"
#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/geometry/silhouette.h"
#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"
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

void check_surface(const Sketch& sketch, Expected expected, const ContourSurfaceOptions& options = {}) {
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
}

TEST(ContourSurface, CorpusDrawingsBecomeClosedSurfacesOfTheirGenus) {
  const std::vector<std::pair<std::string, Expected>> cases = {
      {"circle", {0, 1}}, {"cigar", {0, 1}}, {"torus", {1, 1}}, {"two_blobs", {0, 2}}, {"bean", {0, 1}}};
  for (const auto& [name, expected] : cases) {
    SCOPED_TRACE(name);
    check_surface(sketch(name), expected);
  }
}

}  // namespace
}  // namespace inkshape::core
