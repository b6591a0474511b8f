#include "inkshape/core/blobs/blob.h"

#include <gtest/gtest.h>

#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/geometry/silhouette.h"
#include "inkshape/core/io/sketch_json.h"
#include "inkshape/core/sketch/errors.h"

#include "core/mesh_angles.h"
#include "core/stroke_fill.h"
#include "test_data.h"

namespace inkshape::core {
namespace {

using test_fixtures::fill_stroke;

Sketch sketch(const std::string& name) { return parse_sketch_json(test::read_file("sketches/" + name + ".json")); }

class SingleBlob : public ::testing::TestWithParam<std::string> {};

// Every single-stroke sketch: a closed genus-0 manifold whose silhouette from +z is the drawing.
TEST_P(SingleBlob, ClosedGenus0AndItsSilhouetteIsTheDrawing) {
  const Sketch sk = sketch(GetParam());
  const View view{sk.canvas};
  for (const Stroke& stroke : sk.strokes) {
    const Blob b = inflate_stroke(stroke, view, {});
    const MeshTopology t = mesh_topology(b.mesh);
    EXPECT_TRUE(t.closed);
    EXPECT_TRUE(t.manifold);
    EXPECT_TRUE(t.oriented);
    EXPECT_EQ(t.components, 1);
    EXPECT_EQ(t.genus, 0);
    EXPECT_GT(mesh_volume(b.mesh), 0.0);
    const double iou = intersection_over_union(rasterize_silhouette(b.mesh, view), fill_stroke(stroke, sk.canvas));
    EXPECT_GE(iou, 0.95) << GetParam();
    RecordProperty("iou", std::to_string(iou));
  }
}

INSTANTIATE_TEST_SUITE_P(Sketches, SingleBlob, ::testing::Values("circle", "cigar", "two_blobs", "animal_blobs"));

// seed §4.3.1 method (2): a cigar gets a round cross-section, about as thick as it is wide.
TEST(Blob, CigarIsAboutAsThickAsItIsWide) {
  const Sketch sk = sketch("cigar");
  const View view{sk.canvas};
  const Blob b = inflate_stroke(sk.strokes[0], view, {});
  const auto [lo, hi] = b.mesh.bounds();
  const Eigen::Vector3d extent = hi - lo;
  const double width_2d = std::min(extent.x(), extent.y());
  EXPECT_NEAR(extent.z(), width_2d, 0.3 * width_2d) << "z " << extent.z() << " 2D width " << width_2d;
}

TEST(Blob, EveryDepthMethodGivesAClosedSurface) {
  const Sketch sk = sketch("circle");
  const View view{sk.canvas};
  for (const DepthMethod m :
       {DepthMethod::centroid, DepthMethod::width, DepthMethod::contour_copies, DepthMethod::curvature_copies}) {
    BlobOptions o;
    o.inflation.depth = m;
    const Blob b = inflate_stroke(sk.strokes[0], view, o);
    const MeshTopology t = mesh_topology(b.mesh);
    EXPECT_TRUE(t.closed && t.manifold && t.oriented) << static_cast<int>(m);
    EXPECT_EQ(t.genus, 0) << static_cast<int>(m);
  }
}

// The improvement of Figure 4.8 is the roundest of the four on a circle (measured: depth/width
// 1.22, 1.43, 2.06 and 0.84 for methods 1, 2, 3 and the curvature copies).
TEST(Blob, CurvatureCopiesAreTheRoundestOnACircle) {
  const Sketch sk = sketch("circle");
  const View view{sk.canvas};
  std::vector<double> roundness;
  for (const DepthMethod m :
       {DepthMethod::centroid, DepthMethod::width, DepthMethod::contour_copies, DepthMethod::curvature_copies}) {
    BlobOptions o;
    o.inflation.depth = m;
    const auto [lo, hi] = inflate_stroke(sk.strokes[0], view, o).mesh.bounds();
    roundness.push_back(std::abs((hi - lo).z() / (hi - lo).x() - 1.0));
  }
  EXPECT_LT(roundness[3], 0.2);
  EXPECT_EQ(std::min_element(roundness.begin(), roundness.end()) - roundness.begin(), 3);
}

TEST(Blob, ADrawingInARotatedViewLiesOnThePlaneNormalToThatView) {
  const Sketch sk = sketch("circle");
  View view{sk.canvas};
  view.rotation =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // looking along -x... rotated
  const Blob b = inflate_stroke(sk.strokes[0], view, {});
  EXPECT_TRUE(mesh_topology(b.mesh).closed);
  // Seen from that view, the silhouette is the drawing.
  EXPECT_GE(intersection_over_union(rasterize_silhouette(b.mesh, view), fill_stroke(sk.strokes[0], sk.canvas)), 0.95);
}

Stroke polyline(std::vector<std::pair<double, double>> pts) {
  Stroke s;
  for (auto [x, y] : pts) s.points.push_back({x, y});
  return s;
}

Stroke circle_stroke(double cx, double cy, double r, int n = 64, double turns = 1.0) {
  Stroke s;
  for (int i = 0; i <= n; ++i) {
    const double a = turns * 2 * M_PI * i / n;
    s.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return s;
}

TEST(Blob, BadStrokesAreRejectedWithTheirReason) {
  const View view{};
  auto reason = [&](const Stroke& s) {
    try {
      inflate_stroke(s, view, {});
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(reason(polyline({{10, 10}, {10, 10}, {10, 10}})).find("fewer than 3"), std::string::npos);
  EXPECT_NE(reason(polyline({{100, 100}, {300, 100}, {500, 100}})).find("open"), std::string::npos);
  EXPECT_NE(reason(polyline({{100, 100}, {400, 100}, {400, 400}, {100, 100.5}, {100.2, 100}})).find("accepted"),
            std::string::npos);
  // A figure eight.
  EXPECT_NE(reason(polyline({{100, 100}, {300, 300}, {300, 100}, {100, 300}, {100, 100}})).find("crosses itself"),
            std::string::npos);
  // A zig-zag that goes back over itself encloses nothing.
  EXPECT_NE(reason(polyline({{100, 100}, {300, 100}, {100.5, 100}})).find("area"), std::string::npos);
}

// The display mesh (docs/implicit_surfaces.md §4) on every blob sketch: a closed genus-0 manifold
// of well-shaped triangles, each vertex within 0.25 px of the implicit, whose silhouette is the
// drawing's to 0.995, in at most the triangle budget.
TEST_P(SingleBlob, TheDisplayMeshIsLightWellShapedAndTrueToTheSurface) {
  const Sketch sk = sketch(GetParam());
  const View view{sk.canvas};
  std::size_t triangles = 0;
  for (const Stroke& stroke : sk.strokes) {
    const Blob b = inflate_stroke(stroke, view, {});
    const MeshTopology t = mesh_topology(b.mesh);
    EXPECT_TRUE(t.closed && t.manifold && t.oriented);
    EXPECT_EQ(t.genus, 0);
    EXPECT_LE(test_fixtures::share_with_angle_under(b.mesh, 20), 0.01);
    EXPECT_EQ(test_fixtures::share_with_angle_under(b.mesh, 5), 0.0);
    double worst = 0;
    for (const Eigen::Vector3d& p : b.mesh.positions) {
      Eigen::Vector3d g;
      worst = std::max(worst, std::abs(b.surface.value_and_gradient(p, g)) / g.norm());
    }
    EXPECT_LE(worst * view.pixels_per_unit(), 0.25);
    EXPECT_GE(intersection_over_union(rasterize_silhouette(b.mesh, view), fill_stroke(stroke, sk.canvas)), 0.995);
    triangles += b.mesh.triangles.size();
  }
  if (GetParam() == "circle") {
    EXPECT_LE(triangles, 3000u);
  } else if (GetParam() == "animal_blobs") {
    EXPECT_LE(triangles, 25000u);
  }
  RecordProperty("triangles", std::to_string(triangles));
}

// 300 closed strokes 16-80 px across, on a grid so that none overlaps: at most 1,000 triangles
// each on average (the polygonization alone gave 7,600).
TEST(Blob, ManySmallStrokesStayLight) {
  const View view{};
  std::size_t triangles = 0;
  for (int i = 0; i < 300; ++i) {
    const double d = 16 + (i * 37 % 65);  // 16..80 px
    const double cx = 50 + (i % 20) * 48.0, cy = 40 + (i / 20) * 46.0;
    const Blob b = i % 2 ? inflate_stroke(circle_stroke(cx, cy, d / 2, 32), view, {})
                         : inflate_stroke(polyline({{cx - d / 2, cy - d / 4},
                                                    {cx + d / 2, cy - d / 4},
                                                    {cx + d / 2, cy + d / 4},
                                                    {cx - d / 2, cy + d / 4},
                                                    {cx - d / 2, cy - d / 4}}),
                                          view, {});
    EXPECT_TRUE(mesh_topology(b.mesh).closed) << i;
    triangles += b.mesh.triangles.size();
  }
  EXPECT_LE(triangles, 300000u);
  RecordProperty("triangles", std::to_string(triangles));
}

TEST(Blob, AStrokeTooSmallForABlobIsRefusedWithBothSizes) {
  const View view{};
  try {
    inflate_stroke(circle_stroke(300, 300, 1.0, 16), view, {});
    ADD_FAILURE() << "a 2 px stroke was inflated";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "stroke is 2.0 px across; a blob needs a stroke at least 4 px across");
  }
  EXPECT_FALSE(inflate_stroke(circle_stroke(300, 300, 2.0, 16), view, {}).mesh.triangles.empty());
}

TEST(Blob, SmallGapsCloseAndOvershootsAreTrimmed) {
  const View view{};
  Stroke gap = circle_stroke(500, 400, 150, 64, 0.97);  // ~28 px gap
  EXPECT_TRUE(mesh_topology(inflate_stroke(gap, view, {}).mesh).closed);
  Stroke overshoot = circle_stroke(500, 400, 150, 64, 1.12);  // passes its start
  const Blob b = inflate_stroke(overshoot, view, {});
  EXPECT_TRUE(mesh_topology(b.mesh).closed);
  EXPECT_EQ(mesh_topology(b.mesh).genus, 0);
}

TEST(Blob, TinyAndHugeStrokesStayClosedManifolds) {
  const View view{};
  for (const double r : {3.0, 8.0, 3000.0}) {
    const Blob b = inflate_stroke(circle_stroke(500, 400, r, 48), view, {});
    const MeshTopology t = mesh_topology(b.mesh);
    EXPECT_TRUE(t.closed && t.manifold) << r;
    EXPECT_EQ(t.genus, 0) << r;
    const auto [lo, hi] = b.mesh.bounds();
    EXPECT_NEAR((hi - lo).x(), 2 * r / view.pixels_per_unit(), 0.1 * 2 * r / view.pixels_per_unit()) << r;
  }
}

// A blob far longer than it is thin (a circle with one point 5,000 px off: found by fuzzing) is
// polygonized no finer than its extent over max_cells_per_extent: the halving for its missed tip
// went down to min_cell, 23.5 million field evaluations and 27 s; the default floor takes 2.6
// million. The test floors coarser still, to stay quick, and checks the spike is meshed.
TEST(Blob, ABlobFarLongerThanItIsThinHasABoundedCost) {
  const View view{};
  Stroke spiked = circle_stroke(512, 384, 120, 64);
  spiked.points[8].x = 5000;
  BlobOptions o;
  o.max_cells_per_extent = 256;
  const Blob b = inflate_stroke(spiked, view, o);
  EXPECT_LT(b.stats.field_evaluations, 1'000'000u);
  EXPECT_TRUE(mesh_topology(b.mesh).closed);
  const auto [lo, hi] = b.mesh.bounds();
  EXPECT_GT((hi - lo).x(), 0.5 * 4500 / view.pixels_per_unit());
}

}  // namespace
}  // namespace inkshape::core
