#include "inkshape/core/scene/contour_parts.h"

#include <gtest/gtest.h>

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// The part's frame sits at the surface's centre of mass and its mesh, placed there, is the world
// surface unchanged; it carries the drawing it was built from.
TEST(ContourParts, APartPlacesTheWorldSurfaceAtItsCentre) {
  const ContourSurface surface = build_contour_surface(sketch("bean"));
  Scene scene;
  const PartId id = add_contour_surface(scene, surface, sketch("bean").strokes, "bean");
  const Part& p = scene.part(id);
  EXPECT_EQ(p.origin, "contour");
  ASSERT_NE(p.contour(), nullptr);
  EXPECT_EQ(p.contour()->alternative, 0);
  EXPECT_EQ(p.blob(), nullptr);
  const Eigen::Isometry3d world = scene.world_transform(id);
  EXPECT_LT((world.translation() - centre_of_mass(surface.mesh)).norm(), 1e-12);
  for (std::size_t v = 0; v < surface.mesh.positions.size(); ++v)
    EXPECT_LT((world * p.mesh().positions[v] - surface.mesh.positions[v]).norm(), 1e-9);
}

}  // namespace
}  // namespace inkshape::core
