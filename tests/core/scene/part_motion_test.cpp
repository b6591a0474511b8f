#include "inkshape/core/scene/part_motion.h"

#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// seed §4.1: children follow their parent, whatever moves it.
TEST(PartMotion, ChildrenFollowTheirParent) {
  Session s = session_of("animal_blobs");
  Scene scene = s.scene();
  const Eigen::Vector3d leg_before = centre_of_mass(scene.world_mesh(2));
  translate_part(scene, 1, {0.5, -0.25, 0.1});
  EXPECT_LT((centre_of_mass(scene.world_mesh(2)) - leg_before - Eigen::Vector3d(0.5, -0.25, 0.1)).norm(), 1e-9);
  const Eigen::Vector3d pivot = pivot_point(scene, 1, Pivot::centre_of_mass);
  const Eigen::Vector3d leg_mid = centre_of_mass(scene.world_mesh(2));
  rotate_part(scene, 1, Eigen::Vector3d::UnitY(), M_PI / 2, Pivot::centre_of_mass);
  const Eigen::Vector3d expected = pivot + Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()) * (leg_mid - pivot);
  EXPECT_LT((centre_of_mass(scene.world_mesh(2)) - expected).norm(), 1e-9);
  // The body rotated about its own centre of mass stays there.
  EXPECT_LT((pivot_point(scene, 1, Pivot::centre_of_mass) - pivot).norm(), 1e-9);
}

TEST(PartMotion, ViewPlaneDragFollowsThePen) {
  const View view{};
  const Eigen::Vector3d d = view_plane_drag(view, 170.666666, -85.333333);  // 1 and 0.5 world units
  EXPECT_NEAR(d.x(), 1.0, 1e-5);
  EXPECT_NEAR(d.y(), 0.5, 1e-5);
  EXPECT_NEAR(d.z(), 0.0, 1e-12);
}

TEST(PartMotion, GroundDragStaysOnTheGround) {
  // Seen from above at 60 degrees: the shadow follows the pen and y never changes.
  View view{};
  view.rotation = Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d d = ground_drag(view, {500, 500}, {600, 450}, -1.0);
  EXPECT_NEAR(d.y(), 0.0, 1e-12);
  // Projected back, the displacement is the drag.
  const Eigen::Vector3d a = view.world_to_canvas(Eigen::Vector3d(0, -1, 0));
  const Eigen::Vector3d b = view.world_to_canvas(Eigen::Vector3d(0, -1, 0) + d);
  EXPECT_NEAR(b.x() - a.x(), 100, 1e-6);
  EXPECT_NEAR(b.y() - a.y(), -50, 1e-6);
  // The sketching view sees the ground edge-on: down the canvas comes toward the viewer.
  const Eigen::Vector3d toward = ground_drag(View{}, {500, 500}, {500, 540}, -1.0);
  EXPECT_GT(toward.z(), 0.0);
  EXPECT_NEAR(toward.y(), 0.0, 1e-12);
}

TEST(PartMotion, ParentIntersectionPivotLiesInsideTheParent) {
  Session s = session_of("animal_blobs");
  const Scene& scene = s.scene();
  const Eigen::Vector3d p = pivot_point(scene, 2, Pivot::parent_intersection);
  EXPECT_LT(world_blob(scene, 1).surface.value(p), 0.0);
  EXPECT_GT((p - pivot_point(scene, 2, Pivot::centre_of_mass)).norm(), 0.05);
}

TEST(PartMotion, BadArgumentsAreErrors) {
  Scene scene;
  EXPECT_THROW(translate_part(scene, 1, {1, 0, 0}), InvalidOperation);
  Session s = session_of("circle");
  Scene sc = s.scene();
  EXPECT_THROW(rotate_part(sc, 1, Eigen::Vector3d::Zero(), 1.0, Pivot::centre_of_mass), InvalidOperation);
  EXPECT_THROW(translate_part(sc, 1, {NAN, 0, 0}), InvalidOperation);
  EXPECT_EQ(sc, s.scene());
}

}  // namespace
}  // namespace inkshape::core
