#include "inkshape/core/sketch/camera.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

#include "curves/curve_fixtures.h"

namespace inkshape::core {
namespace {

using test_fixtures::camera;

// A canvas point's ray holds every world point that projects there, for both projections; the
// view plane is where they agree with View.
TEST(Camera, EveryPointOfAPixelsRayProjectsToThatPixel) {
  for (Projection p : {Projection::orthographic, Projection::perspective}) {
    const Camera c = camera(40, -25, p);
    for (const Eigen::Vector2d& px : {Eigen::Vector2d(512, 384), Eigen::Vector2d(100, 700), Eigen::Vector2d(900, 50)}) {
      const Ray r = c.ray(px);
      EXPECT_NEAR(r.direction.norm(), 1.0, 1e-12);
      for (double t : {1.0, 15.0, 22.0}) {
        const Eigen::Vector3d q = c.project(r.origin + t * r.direction);
        EXPECT_LT((q.head<2>() - px).norm(), 1e-9) << t;
      }
      const Eigen::Vector3d on_plane = c.on_view_plane(px);
      EXPECT_NEAR(on_plane.dot(c.view.toward_eye()), 0.0, 1e-12);
      EXPECT_LT((c.project(on_plane).head<2>() - px).norm(), 1e-9);
      EXPECT_LT((c.view.world_to_canvas(on_plane).head<2>() - px).norm(), 1e-9);
    }
  }
}

TEST(Camera, ASightLineIsSeenAsOnePointAndPerspectiveShrinksWithDistance) {
  for (Projection p : {Projection::orthographic, Projection::perspective}) {
    const Camera c = camera(-70, 10, p);
    const Eigen::Vector3d point(0.8, -0.4, 1.1);
    const Ray s = c.sight_line(point);
    EXPECT_LT((c.project(point + 3 * s.direction).head<2>() - c.project(point).head<2>()).norm(), 1e-9);
  }
  const Camera persp = camera(0, 0, Projection::perspective);
  const double near = persp.project({1, 0, 2}).x() - 512, far = persp.project({1, 0, -2}).x() - 512;
  EXPECT_GT(near, far);
  EXPECT_NEAR(near / far, (20.0 + 2) / (20.0 - 2), 1e-9);
  EXPECT_THROW((void)persp.project({0, 0, 25}), InvalidInput);  // behind the eye
}

}  // namespace
}  // namespace inkshape::core
