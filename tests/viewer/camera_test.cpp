#include "inkshape/viewer/camera.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace inkshape::viewer {
namespace {

/// Where the renderer draws canvas point `p`: on the plane through the origin facing the eye,
/// through the camera's own view and projection matrices to window px (y down).
Eigen::Vector2d drawn_at(const Camera& c, const Eigen::Vector2d& p, const Eigen::Vector2i& window,
                         const Eigen::Vector2i& canvas) {
  const double s = 6.0 / canvas.x();
  const Eigen::Matrix4d view = c.view();
  const Eigen::Vector3d world = view.topLeftCorner<3, 3>().transpose() *
                                Eigen::Vector3d((p.x() - canvas.x() / 2.0) * s, (canvas.y() / 2.0 - p.y()) * s, 0);
  const Eigen::Vector4d clip = c.projection(window.x(), window.y()) * view * world.homogeneous();
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  return {(ndc.x() + 1) / 2 * window.x(), (1 - ndc.y()) / 2 * window.y()};
}

// A press reaches the canvas point drawn under it, in the sketching view and orbited, panned and
// zoomed, in a window the size of the canvas or not.
TEST(Camera, APressReachesTheCanvasPointDrawnUnderIt) {
  std::vector<Camera> cameras(4);
  cameras[1].yaw = 35;
  cameras[1].pitch = -20;
  cameras[2].zoom = 2.5;
  cameras[2].pan = {0.7, -0.4};
  cameras[3].yaw = -60;
  cameras[3].zoom = 0.6;
  cameras[3].pan = {-1.2, 0.3};
  for (const Eigen::Vector2i& window : {Eigen::Vector2i(1024, 768), Eigen::Vector2i(1600, 900)}) {
    for (const Camera& c : cameras) {
      const Eigen::Vector2i canvas(1024, 768);
      for (const Eigen::Vector2d& p :
           {Eigen::Vector2d(512, 384), Eigen::Vector2d(100, 650), Eigen::Vector2d(900, 40)}) {
        const Eigen::Vector2d w = drawn_at(c, p, window, canvas);
        EXPECT_LT((c.canvas_point(w, window, canvas) - p).norm(), 1e-6) << c.yaw << " " << c.zoom;
      }
      // A canvas px spans window_px_per_canvas_px window px.
      const Eigen::Vector2d a = drawn_at(c, {300, 300}, window, canvas), b = drawn_at(c, {310, 300}, window, canvas);
      EXPECT_NEAR((b - a).norm() / 10, c.window_px_per_canvas_px(window, canvas), 1e-9);
    }
  }
  // The sketching view with the window the canvas' size: window px are canvas px.
  EXPECT_LT((Camera{}.canvas_point({200, 100}, {1024, 768}, {1024, 768}) - Eigen::Vector2d(200, 100)).norm(), 1e-9);
}

// The rotation the daemon is told (protocol camera frame) is the view's own, world to view as the
// daemon's View: a yaw of 90° puts the eye on -x, looking down +x, the up row y.
TEST(Camera, TheRotationSentToTheDaemonIsTheViews) {
  Camera c;
  c.yaw = 90;
  const Eigen::Matrix3d r = c.rotation();
  EXPECT_TRUE(r.isApprox(c.view().topLeftCorner<3, 3>()));
  EXPECT_TRUE(r.row(2).isApprox(Eigen::RowVector3d(-1, 0, 0)));
  EXPECT_TRUE(r.row(1).isApprox(Eigen::RowVector3d(0, 1, 0)));
  c.pitch = 30;
  c.pan = {1, 2};  // the viewer's own: not the daemon's view
  c.zoom = 3;
  EXPECT_TRUE((c.rotation() * c.rotation().transpose()).isIdentity(1e-12));
  EXPECT_TRUE(c.rotation().isApprox(c.view().topLeftCorner<3, 3>()));
}

}  // namespace
}  // namespace inkshape::viewer
