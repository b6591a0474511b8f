#include "inkshape/host/daemon/scene_frames.h"

#include <cmath>

#include <gtest/gtest.h>

#include "inkshape/core/blobs/blob.h"
#include "inkshape/core/io/scene_export.h"
#include "inkshape/core/scene/blob_parts.h"

#include "fake_tool_context.h"

namespace inkshape::host {
namespace {

core::Scene two_blobs(core::PartId& first, core::PartId& second) {
  const auto strokes = test::sketch_strokes("two_blobs");
  const core::View view;
  core::Scene scene;
  first = core::add_blob(scene, core::inflate_stroke(strokes.at(0), view, {}), view, "blob1");
  second = core::add_blob(scene, core::inflate_stroke(strokes.at(1), view, {}), view, "blob2");
  return scene;
}

TEST(SceneFrames, AMeshFrameIsThePartInItsFrameWithItsWorldTransformAndParent) {
  core::PartId a = 0, b = 0;
  const core::Scene scene = two_blobs(a, b);
  const protocol::MeshFrame f = mesh_frame(scene, b);
  EXPECT_EQ(f.part, b);
  EXPECT_EQ(f.parent, scene.part(b).parent);
  const core::Mesh& m = scene.part(b).mesh();
  ASSERT_EQ(f.positions.size(), 3 * m.positions.size());
  ASSERT_EQ(f.indices.size(), 3 * m.triangles.size());
  // Column-major: the frame's transform times a local vertex is the world mesh's vertex.
  const core::Mesh world = scene.world_mesh(b);
  const Eigen::Map<const Eigen::Matrix4f> t(f.transform.data());
  const Eigen::Vector4f v = t * Eigen::Vector4f(f.positions[0], f.positions[1], f.positions[2], 1);
  EXPECT_NEAR((v.head<3>().cast<double>() - world.positions[0]).norm(), 0, 1e-5);
}

TEST(SceneFrames, APartsInfoIsItsExportNameAndItsViewerColour) {
  core::PartId a = 0, b = 0;
  const core::Scene scene = two_blobs(a, b);
  const protocol::PartInfo info = part_info(scene, a);
  EXPECT_EQ(info.name, core::export_name(scene.part(a)));
  EXPECT_EQ(info.name, "part" + std::to_string(a) + "_blob1");
  EXPECT_EQ(info.colour, protocol::part_colour(a));
}

TEST(SceneFrames, ACameraFrameIsSnappedToARotationOrRefused) {
  const core::Camera base;
  protocol::ViewCamera c;
  const double s = std::sin(0.5), k = std::cos(0.5);
  c.rotation = {static_cast<float>(k), 0, static_cast<float>(s), 0, 1, 0, static_cast<float>(-s), 0,
                static_cast<float>(k)};
  c.projection = protocol::ViewCamera::Projection::perspective;
  c.eye_distance = 12;
  const auto got = camera_from_frame(c, base);
  ASSERT_TRUE(got);
  EXPECT_NEAR((got->view.rotation * got->view.rotation.transpose() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(got->view.rotation(0, 2), s, 1e-6);
  EXPECT_EQ(got->projection, core::Projection::perspective);
  EXPECT_EQ(got->eye_distance, 12);
  c.rotation = {2, 0, 0, 0, 1, 0, 0, 0, 1};  // a stretch
  EXPECT_FALSE(camera_from_frame(c, base));
  c.rotation = {-1, 0, 0, 0, 1, 0, 0, 0, 1};  // a mirror
  EXPECT_FALSE(camera_from_frame(c, base));
}

TEST(SceneFrames, ChangesAreWhatMovedWhatWentAndWhatCame) {
  core::PartId a = 0, b = 0;
  core::Scene scene = two_blobs(a, b);
  std::map<core::PartId, PublishedPart> published;
  SceneChanges ch = scene_changes(scene, published);
  EXPECT_EQ(ch.changed.size(), 2u);
  EXPECT_TRUE(ch.removed.empty());
  ch = scene_changes(scene, published);
  EXPECT_TRUE(ch.changed.empty());  // nothing new: nothing to send
  scene.remove(b);
  ch = scene_changes(scene, published);
  EXPECT_EQ(ch.removed, std::vector<core::PartId>{b});
}

TEST(SceneFrames, AMovedReshapedOrReparentedPartIsSentAgainAndOnlyIt) {
  core::PartId a = 0, b = 0;
  core::Scene scene = two_blobs(a, b);
  std::map<core::PartId, PublishedPart> published;
  static_cast<void>(scene_changes(scene, published));
  Eigen::Isometry3d moved = scene.world_transform(a);
  moved.translation().x() += 0.01;
  scene.set_world_transform(a, moved);
  EXPECT_EQ(scene_changes(scene, published).changed, std::vector<core::PartId>{a});
  // A new shape, even with the same mesh, is another shape (an edit made it).
  const core::Part& pb = scene.part(b);
  scene.edit(b).shape = core::make_shape(pb.mesh(), pb.shape->payload);
  EXPECT_EQ(scene_changes(scene, published).changed, std::vector<core::PartId>{b});
  scene.reparent(b, a);
  EXPECT_EQ(scene_changes(scene, published).changed, std::vector<core::PartId>{b});
  published[a] = {};  // a preview was shown instead
  EXPECT_EQ(scene_changes(scene, published).changed, std::vector<core::PartId>{a});
  EXPECT_TRUE(scene_changes(scene, published).changed.empty());
}

}  // namespace
}  // namespace inkshape::host
