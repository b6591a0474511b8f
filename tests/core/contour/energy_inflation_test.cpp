#include "inkshape/core/contour/energy_inflation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "inkshape/core/contour/embedding.h"
#include "inkshape/core/contour/stack_order.h"

#include "inkshape/core/contour/contour_surface.h"

#include "contour_fixtures.h"
#include "fidelity_measures.h"
#include "oracle_surfaces.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// Monster Mash's check (docs/contour_surfaces.md §5): on a disc -Lap f = 4 gives f = r^2 - |x|^2,
// so sqrt(f) is a hemisphere: its top is the radius, and it rises vertically from the rim.
TEST(EnergyInflation, ADiscBecomesAHemisphereOnEachSide) {
  const Paneled p = paneled(labeled("circle"));
  const InflationFields fields = inflation_fields(p.triangulation, p.paneling, 1.0);
  const double radius = 200;  // the corpus circle: centre (512, 384), radius 200 px
  double top = 0;
  for (double f : fields.f) top = std::max(top, std::sqrt(f));
  EXPECT_NEAR(top, radius, 0.02 * radius);
  for (std::size_t v = 0; v < fields.s.size(); ++v) {
    if (p.paneling.on_fold[v]) continue;
    EXPECT_NEAR(std::abs(fields.s[v]), 1.0, 1e-6);
    const Eigen::Vector2d x = p.triangulation.points[p.paneling.point[v]] - Eigen::Vector2d(512, -384);
    EXPECT_NEAR(fields.f[v], radius * radius - x.squaredNorm(), 0.03 * radius * radius);
  }
}

// The bean's back lobe: its front sheet meets the front lobe at the hidden fold C -> H from behind
// (it is that fold's back sheet) and folds over at H -> T in front, so its side field turns from
// -1 to +1 across it.
TEST(EnergyInflation, ASheetBetweenAFoldItBacksAndOneItFrontsTurnsSmoothly) {
  const Paneled p = paneled(labeled("bean"));
  const InflationFields fields = inflation_fields(p.triangulation, p.paneling, 1.0);
  double lowest = 1, highest = -1;
  for (std::size_t f = 0; f < p.paneling.triangles.size(); ++f)
    if (p.paneling.triangle_sheet[f] == 2)
      for (int v : p.paneling.triangles[f])
        if (!p.paneling.on_fold[v]) lowest = std::min(lowest, fields.s[v]), highest = std::max(highest, fields.s[v]);
  EXPECT_LT(lowest, -0.5);
  EXPECT_GT(highest, 0.5);
}

TEST(EnergyInflation, StacksStayApart) {
  for (const LabeledDrawing& d : {labeled("bean"), tilted_torus(), labeled("two_blobs")}) {
    const Paneled p = paneled(d);
    const std::vector<double> z =
        inflate_energy(p.triangulation, p.paneling, embed_paneling(p.drawing, p.triangulation, p.paneling));
    EXPECT_EQ(stack_order_violations(p.paneling, z), 0u);
  }
}

/// The mean distance between the surface of a sweep drawing and its true surface, both ways, after
/// the best shift in depth, over the drawing's width (tests/core/fidelity_measures.h).
double distance_to_truth(const std::vector<test_oracle::OracleScene>& scenes, const std::string& name,
                         const EnergyInflationOptions& energy = {}) {
  const test_oracle::OracleScene& scene = test_oracle::scene_named(scenes, name);
  ContourSurfaceOptions o;
  o.energy = energy;
  const ContourSurface s = build_contour_surface(test_oracle::visible_contours(scene.meshes).sketch, o);
  return test_oracle::distance_to_truth(s.mesh.positions, scene).mean;
}

// Round cross-sections (round_sections.h): drawings that show their shape come within 1.5 % of
// the true surface (sqrt(f) alone: 1.9-2.6 %, the tube sqrt(2) too deep).
TEST(EnergyInflation, RoundBodiesComeOutRound) {
  const auto scenes = test_oracle::fidelity_scenes();
  for (const std::string name : {"torus tilted 0", "capsule", "ellipsoid long"})
    EXPECT_LT(distance_to_truth(scenes, name), 0.015) << name;
}

// A body that passes behind itself (the bean's back lobe, a tilted torus's far side) is deeper
// than two bodies one behind the other: folded_layer_step. The bean came 13 % of its width from
// the truth with one step for all (7 % now); separate bodies keep theirs (the body with legs 3.9 %,
// now 1.3 %). The tilted torus: ARingDrawnAsAnEllipseIsTilted.
TEST(EnergyInflation, ABodyFoldedBehindItselfHasItsDepth) {
  const auto scenes = test_oracle::fidelity_scenes();
  EXPECT_LT(distance_to_truth(scenes, "bean 60/-60"), 0.08);
  EXPECT_LT(distance_to_truth(scenes, "body with legs behind and in front"), 0.025);
  EnergyInflationOptions one_step;
  one_step.folded_layer_step = 1.0;
  EXPECT_GT(distance_to_truth(scenes, "bean 60/-60", one_step), 0.1);
}

// A ring lies in its most compact plane (component_tilt.h): the torus tilted 40 degrees, two nested
// ellipses with no tee or cusp, was built flat, 8.0 % of its width from the truth; tilted, 1.2 %.
// Its drawing does not tell the mirror, and ours is seen from above (ComponentTilt tests): near the
// sweep's torus mirrored in depth (the oracle's is seen from below). With two tees and two cusps the embedding
// tells the mirror: the torus tilted 66 degrees 6.0 % -> 2.2 %.
TEST(EnergyInflation, ARingDrawnAsAnEllipseIsTilted) {
  const auto scenes = test_oracle::fidelity_scenes();
  const test_oracle::OracleScene& flat = test_oracle::scene_named(scenes, "torus tilted 40");
  const ContourSurface s = build_contour_surface(test_oracle::visible_contours(flat.meshes).sketch);
  EXPECT_LT(test_oracle::distance_to_truth(s.mesh.positions, test_oracle::mirrored_in_depth(flat)).mean, 0.02);
  EnergyInflationOptions untilted;
  untilted.tilt_rings = false;
  EXPECT_LT(distance_to_truth(scenes, "torus tilted 66"), 0.03);
  EXPECT_GT(distance_to_truth(scenes, "torus tilted 66", untilted), 0.05);
}

// The offset smoothed: no rim sticks out of the surface in a horn (the tilted torus's rim bent by
// up to 158 degrees with the deeper layers and a raw offset, the bean's tee by 157).
TEST(EnergyInflation, TheRimHasNoHorns) {
  const auto scenes = test_oracle::fidelity_scenes();
  for (const auto& [name, most] : {std::pair{"torus tilted 66", 100.0}, std::pair{"bean 60/-60", 125.0}}) {
    const auto& scene = test_oracle::scene_named(scenes, name);
    const ContourSurface s = build_contour_surface(test_oracle::visible_contours(scene.meshes).sketch);
    const auto angles = fidelity::dihedral_angles(s.mesh.positions, s.mesh.triangles);
    EXPECT_LT(*std::max_element(angles.begin(), angles.end()), most) << name;
  }
}

}  // namespace
}  // namespace inkshape::core
