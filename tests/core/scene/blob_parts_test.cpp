#include "inkshape/core/scene/blob_parts.h"

#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// add_blob puts the part's frame at the blob's centre of mass; world_blob gives back the same
// surface and mesh in world coordinates wherever the part has since moved.
TEST(BlobParts, WorldBlobFollowsThePartsFrame) {
  const View view;
  Blob blob = inflate_stroke(circle_stroke(400, 300, 80), view, {});
  const Blob original = blob;
  Scene scene;
  const PartId id = add_blob(scene, std::move(blob), view, "disc");
  const Part& p = scene.part(id);
  ASSERT_NE(p.blob(), nullptr);
  EXPECT_EQ(p.origin, "inflate");
  EXPECT_TRUE(scene.world_transform(id).translation().isApprox(centre_of_mass(original.mesh), 1e-9));
  EXPECT_LT(centre_of_mass(p.mesh()).norm(), 1e-9);  // the mesh is centred in its own frame

  const Eigen::Isometry3d moved = Eigen::Translation3d(0.5, -0.25, 0.1) * scene.world_transform(id) *
                                  Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY());
  scene.set_world_transform(id, moved);
  const Blob world = world_blob(scene, id);
  EXPECT_EQ(world.width, original.width);
  ASSERT_EQ(world.mesh.positions.size(), original.mesh.positions.size());
  for (std::size_t i = 0; i < world.mesh.positions.size(); i += 97) {
    // The world mesh is the part mesh moved; its vertices are within the display mesh's bound
    // (BlobMeshOptions::max_offset_px, 0.25 px) of the world surface.
    EXPECT_TRUE(world.mesh.positions[i].isApprox(scene.world_transform(id) * p.mesh().positions[i], 1e-9));
    Eigen::Vector3d g;
    const double f = world.surface.value_and_gradient(world.mesh.positions[i], g);
    EXPECT_LT(std::abs(f) / g.norm(), 0.25 / view.pixels_per_unit());
  }
}

TEST(BlobParts, UnknownPartsAreInvalidOperations) {
  Scene scene;
  EXPECT_THROW(world_blob(scene, 7), InvalidOperation);
  EXPECT_THROW(merge_parts(scene, {1, 2}, {}, {}, View{}, {}), InvalidOperation);
  EXPECT_THROW(oversketch_part(scene, 3, circle_stroke(0, 0, 10), View{}, {}, {}), InvalidOperation);
}

// Over-sketching refits a part in place: the same id, transform and children, a new shape.
TEST(BlobParts, OversketchKeepsThePartsPlaceAndReplacesItsShape) {
  Session s = session_of("animal_blobs");
  const PartId body = s.scene().ids()[0];
  const Scene& scene = s.scene();
  const auto shape_before = scene.part(body).shape;
  const Eigen::Isometry3d frame_before = scene.world_transform(body);
  const std::vector<PartId> children_before = scene.part(body).children;
  const Mesh world_mesh = scene.world_mesh(body);
  const auto [lo, hi] = world_mesh.bounds();
  // A bump over the top of the body, from silhouette to silhouette.
  const Eigen::Vector3d a = View{}.world_to_canvas({lo.x() + 0.3 * (hi.x() - lo.x()), hi.y(), 0});
  const Eigen::Vector3d b = View{}.world_to_canvas({lo.x() + 0.7 * (hi.x() - lo.x()), hi.y(), 0});
  const Stroke bump = line_stroke({{a.x(), a.y()}, {0.5 * (a.x() + b.x()), a.y() - 30}, {b.x(), b.y()}});
  s.apply(op::Oversketch{body, bump});
  EXPECT_NE(s.scene().part(body).shape, shape_before);
  EXPECT_EQ(s.scene().part(body).origin, "oversketch");
  EXPECT_TRUE(s.scene().world_transform(body).isApprox(frame_before));
  EXPECT_EQ(s.scene().part(body).children, children_before);
}

}  // namespace
}  // namespace inkshape::core
