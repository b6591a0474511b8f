#include "inkshape/core/scene/symmetrize.h"

#include <gtest/gtest.h>

#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// Figure 4.2(d): move the near legs toward the viewer, symmetrize: the far legs appear, mirrored
// about the body's plane.
TEST(Symmetrize, DoublesTheLegsMirroredAboutTheParentsPlane) {
  Session s = session_of("animal_blobs");
  const PartId body = s.scene().ids()[0];
  // The legs are parts 2..5; the head (6) and tail (7) stay on the body's plane.
  std::vector<PartId> children = {2, 3, 4, 5};
  Scene scene = s.scene();
  for (PartId c : children) scene.set_world_transform(c, Eigen::Translation3d(0, 0, 0.4) * scene.world_transform(c));
  // And turn one of them, so rotations are mirrored too.
  scene.set_world_transform(
      children[0], scene.world_transform(children[0]) * Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()));
  const std::vector<PartId> copies = symmetrize(scene, body);
  ASSERT_EQ(copies.size(), children.size());
  EXPECT_EQ(scene.part(body).children.size(), 6 + children.size());  // head and tail not copied

  const Eigen::Isometry3d body_world = scene.world_transform(body);
  const Eigen::Vector3d n = (body_world.linear() * scene.part(body).symmetry_normal).normalized();
  const Eigen::Vector3d o = body_world.translation();
  for (std::size_t i = 0; i < children.size(); ++i) {
    const Mesh a = scene.world_mesh(children[i]);
    const Mesh b = scene.world_mesh(copies[i]);
    ASSERT_EQ(a.positions.size(), b.positions.size());
    double worst = 0;
    for (std::size_t v = 0; v < a.positions.size(); ++v) {
      const Eigen::Vector3d mirrored = a.positions[v] - 2.0 * (a.positions[v] - o).dot(n) * n;
      worst = std::max(worst, (mirrored - b.positions[v]).norm());
    }
    EXPECT_LT(worst, 1e-6) << i;
    // Still a closed outward-facing surface, and the implicit function agrees with the mesh.
    const MeshTopology t = mesh_topology(b);
    EXPECT_TRUE(t.closed && t.oriented);
    EXPECT_GT(mesh_volume(b), 0.0);
    // Its vertices are within the display mesh's 0.25 px of the mirrored implicit.
    const VariationalImplicit f = world_blob(scene, copies[i]).surface;
    Eigen::Vector3d g;
    const double fv = f.value_and_gradient(b.positions[0], g);
    EXPECT_LT(std::abs(fv) / g.norm(), 0.25 / View{}.pixels_per_unit());
    // Its rotation is a rotation (det +1), as the seed's rule gives.
    EXPECT_NEAR(scene.part(copies[i]).local.linear().determinant(), 1.0, 1e-12);
  }
}

TEST(Symmetrize, ChildrenOnThePlaneOnlyIsAnError) {
  Session s = session_of("animal_blobs");
  Scene scene = s.scene();
  EXPECT_THROW(symmetrize(scene, 1), InvalidOperation);  // nothing was moved off the plane
  EXPECT_EQ(scene, s.scene());
}

TEST(Symmetrize, AChildlessPartIsAnError) {
  Session s = session_of("circle");
  Scene scene = s.scene();
  EXPECT_THROW(symmetrize(scene, scene.ids()[0]), InvalidOperation);
  EXPECT_EQ(scene, s.scene());
}

}  // namespace
}  // namespace inkshape::core
