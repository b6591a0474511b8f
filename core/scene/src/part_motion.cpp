#include "inkshape/core/scene/part_motion.h"

#include <cmath>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

void translate_part(Scene& scene, PartId id, const Eigen::Vector3d& d) {
  if (!d.allFinite()) throw InvalidOperation("translation is not finite");
  scene.set_world_transform(id, Eigen::Translation3d(d) * scene.world_transform(id));
}

Eigen::Vector3d view_plane_drag(const View& view, double dx_px, double dy_px) {
  return view.canvas_delta_to_world(dx_px, dy_px);
}

Eigen::Vector3d ground_drag(const View& view, const Eigen::Vector2d& from, const Eigen::Vector2d& to, double ground_y) {
  const Eigen::Vector3d eye = view.toward_eye();
  if (std::abs(eye.y()) > 0.2) {
    // Orthographic rays p + s * eye through each canvas point, cut with the plane y = ground_y.
    auto on_ground = [&](const Eigen::Vector2d& q) {
      const Eigen::Vector3d p = view.canvas_to_world(q.x(), q.y());
      return Eigen::Vector3d(p + ((ground_y - p.y()) / eye.y()) * eye);
    };
    Eigen::Vector3d d = on_ground(to) - on_ground(from);
    d.y() = 0.0;
    return d;
  }
  // Edge-on: right stays right, up on the canvas pushes away from the viewer.
  const Eigen::Vector3d drag = view.canvas_delta_to_world(to.x() - from.x(), to.y() - from.y());
  Eigen::Vector3d right = view.right();
  right.y() = 0.0;
  Eigen::Vector3d away = -eye;
  away.y() = 0.0;
  if (right.norm() < 1e-9 || away.norm() < 1e-9) return Eigen::Vector3d::Zero();
  right.normalize();
  away.normalize();
  return drag.dot(view.right()) * right + drag.dot(view.up()) * away;
}

Eigen::Vector3d pivot_point(const Scene& scene, PartId id, Pivot pivot) {
  const Mesh world = scene.world_mesh(id);
  const PartId parent = scene.part(id).parent;
  const BlobPayload* parent_blob = parent != kNoPart ? scene.part(parent).blob() : nullptr;
  if (pivot == Pivot::parent_intersection && parent_blob) {
    const VariationalImplicit surface = parent_blob->surface.transformed(scene.world_transform(parent));
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::size_t n = 0;
    for (const Eigen::Vector3d& p : world.positions)
      if (surface.value(p) < 0.0) {
        sum += p;
        ++n;
      }
    if (n > 0) return sum / static_cast<double>(n);
  }
  return centre_of_mass(world);
}

void rotate_part(Scene& scene, PartId id, const Eigen::Vector3d& axis, double angle, Pivot pivot) {
  if (!(axis.norm() > 0.0) || !std::isfinite(angle))
    throw InvalidOperation("rotation needs a non-zero axis and a finite angle");
  const Eigen::Vector3d c = pivot_point(scene, id, pivot);
  const Eigen::Isometry3d r =
      Eigen::Translation3d(c) * Eigen::AngleAxisd(angle, axis.normalized()) * Eigen::Translation3d(-c);
  scene.set_world_transform(id, r * scene.world_transform(id));
}

}  // namespace inkshape::core
