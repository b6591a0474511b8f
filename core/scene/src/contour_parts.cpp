#include "inkshape/core/scene/contour_parts.h"

namespace inkshape::core {

PartId add_contour_surface(Scene& scene, const ContourSurface& surface, std::vector<Stroke> strokes, std::string name) {
  const Eigen::Vector3d centre = centre_of_mass(surface.mesh);
  Part p;
  p.name = std::move(name);
  p.shape = make_shape(surface.mesh.transformed(Eigen::Isometry3d(Eigen::Translation3d(-centre))),
                       ContourPayload{std::move(strokes), surface.alternative, {}, centre});
  p.origin = "contour";
  return scene.add(std::move(p), Eigen::Isometry3d(Eigen::Translation3d(centre)));
}

}  // namespace inkshape::core
