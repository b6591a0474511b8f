#include "inkshape/core/geometry/mesh.h"

#include <algorithm>

namespace inkshape::core {

Mesh Mesh::transformed(const Eigen::Isometry3d& t) const {
  Mesh out = *this;
  for (Eigen::Vector3d& p : out.positions) p = t * p;
  for (Eigen::Vector3d& n : out.normals) n = t.linear() * n;
  return out;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> Mesh::bounds() const {
  if (positions.empty()) return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d lo = positions[0], hi = positions[0];
  for (const Eigen::Vector3d& p : positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

void compute_vertex_normals(Mesh& mesh) {
  mesh.normals.assign(mesh.positions.size(), Eigen::Vector3d::Zero());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.positions[t[0]];
    const Eigen::Vector3d n = (mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a);
    for (auto i : t) mesh.normals[i] += n;
  }
  for (auto& n : mesh.normals) n = n.norm() > 0 ? n.normalized() : Eigen::Vector3d::UnitZ();
}

double mesh_volume(const Mesh& mesh) {
  double v = 0.0;
  for (const auto& t : mesh.triangles) v += mesh.positions[t[0]].dot(mesh.positions[t[1]].cross(mesh.positions[t[2]]));
  return v / 6.0;
}

}  // namespace inkshape::core
