#include "inkshape/core/scene/curve_parts.h"

#include "inkshape/core/curves/generalized_cylinder.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

const CurvePayload& curve_payload(const Scene& scene, PartId id) {
  const CurvePayload* c = scene.part(id).curve();  // throws for unknown ids
  if (!c) throw InvalidOperation("part " + std::to_string(id) + " is not a curve");
  return *c;
}

namespace {

Eigen::Vector3d centroid(const std::vector<Eigen::Vector3d>& p) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& x : p) sum += x;
  return sum / static_cast<double>(p.size());
}

}  // namespace

std::vector<Eigen::Vector3d> world_curve(const Scene& scene, PartId id) {
  std::vector<Eigen::Vector3d> out = curve_payload(scene, id).points;
  const Eigen::Isometry3d to_world = scene.world_transform(id);
  for (Eigen::Vector3d& p : out) p = to_world * p;
  return out;
}

Mesh curve_display_mesh(const std::vector<Eigen::Vector3d>& world_points, double radius) {
  CylinderOptions o;
  o.cap_rings = 2;
  return generalized_cylinder(world_points, std::vector<CrossSection>(world_points.size(), circle_section(radius, 8)),
                              o);
}

PartId add_curve(Scene& scene, const std::vector<Eigen::Vector3d>& world_points, std::vector<double> pressure,
                 const Camera& drawn_in, std::string name) {
  if (world_points.size() < 2) throw InvalidInput("a curve needs at least two distinct points");
  const Eigen::Vector3d centre = centroid(world_points);
  const Eigen::Isometry3d to_local(Eigen::Translation3d(-centre));
  CurvePayload payload{{}, std::move(pressure), drawn_in, {}};
  for (const auto& p : world_points) payload.points.push_back(to_local * p);
  Part part;
  part.name = std::move(name);
  part.shape = make_shape(curve_display_mesh(world_points).transformed(to_local), std::move(payload));
  part.symmetry_normal = drawn_in.view.toward_eye();
  part.origin = "curve";
  return scene.add(std::move(part), Eigen::Isometry3d(Eigen::Translation3d(centre)));
}

void set_curve(Scene& scene, PartId id, const std::vector<Eigen::Vector3d>& world_points, const Camera& drawn_in) {
  CurvePayload payload = curve_payload(scene, id);
  const Eigen::Isometry3d to_local = scene.world_transform(id).inverse();
  payload.points.clear();
  for (const auto& p : world_points) payload.points.push_back(to_local * p);
  payload.drawn_in = drawn_in;
  scene.edit(id).shape = make_shape(curve_display_mesh(world_points).transformed(to_local), std::move(payload));
}

}  // namespace inkshape::core
