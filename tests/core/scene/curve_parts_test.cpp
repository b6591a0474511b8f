#include "inkshape/core/scene/curve_parts.h"

#include <gtest/gtest.h>

#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/sketch/errors.h"

#include "curves/curve_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

TEST(CurveParts, ACurvePartKeepsItsWorldPointsWhereverItsFrameGoes) {
  Scene scene;
  const std::vector<Eigen::Vector3d> points = sampled(cord, 30);
  const PartId id = add_curve(scene, points, std::vector<double>(points.size(), 1.0), camera(0), "tail");
  const std::vector<Eigen::Vector3d> back = world_curve(scene, id);
  ASSERT_EQ(back.size(), points.size());
  EXPECT_LT(mean_distance(back, points), 1e-12);
  const MeshTopology t = mesh_topology(scene.part(id).mesh());
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_EQ(scene.part(id).origin, "curve");
  // Moved, it moves; given new points, it keeps its frame and its sections.
  const Eigen::Vector3d shift(0.5, -0.2, 0.1);
  scene.set_world_transform(id, Eigen::Translation3d(shift) * scene.world_transform(id));
  EXPECT_LT((world_curve(scene, id)[4] - (points[4] + shift)).norm(), 1e-12);
  CurvePayload with_section = *scene.part(id).curve();
  with_section.sections.push_back({0.5, circle_section(0.2, 8)});
  scene.edit(id).shape = make_shape(scene.part(id).mesh(), with_section);
  std::vector<Eigen::Vector3d> lifted = world_curve(scene, id);
  for (auto& p : lifted) p.z() += 0.3;
  set_curve(scene, id, lifted, camera(90));
  EXPECT_LT(mean_distance(world_curve(scene, id), lifted), 1e-12);
  EXPECT_EQ(scene.part(id).curve()->sections.size(), 1u);
  EXPECT_EQ(scene.part(id).curve()->drawn_in, camera(90));
}

TEST(CurveParts, APartThatIsNotACurveOrTooShortIsRefused) {
  Scene scene;
  EXPECT_THROW((void)add_curve(scene, {{0, 0, 0}}, {1}, camera(0), "dot"), InvalidInput);
  Part blob;
  blob.shape = make_shape(Mesh{}, BlobPayload{});
  const PartId id = scene.add(std::move(blob), Eigen::Isometry3d::Identity());
  EXPECT_THROW((void)world_curve(scene, id), InvalidOperation);
}

}  // namespace
}  // namespace inkshape::core
