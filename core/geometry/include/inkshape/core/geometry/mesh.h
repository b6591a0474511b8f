#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace inkshape::core {

/// A triangle mesh as plain arrays (what viewers, exporters and tests see). Triangles are
/// counter-clockwise seen from outside; normals are unit, per vertex.
struct Mesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  bool empty() const { return triangles.empty(); }
  /// The mesh with every position and normal transformed.
  Mesh transformed(const Eigen::Isometry3d& t) const;
  /// Axis-aligned bounds of the positions (min, max); both zero for an empty mesh.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds() const;
};

/// Sets every vertex normal to the area-weighted mean of its triangles' normals (+z for a vertex
/// of no area): for meshes made from positions alone (contour surfaces, remeshed surfaces).
void compute_vertex_normals(Mesh& mesh);

/// Signed volume (positive for an outward-oriented closed mesh).
double mesh_volume(const Mesh& mesh);

}  // namespace inkshape::core
