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

/// What a mesh is, topologically: the invariants the tests and the report check.
struct MeshTopology {
  bool closed = false;        // every edge has exactly two faces
  bool manifold = false;      // ... and every vertex's faces form one fan
  bool oriented = false;      // the two faces of every edge traverse it in opposite directions
  int components = 0;
  int euler_characteristic = 0;
  int genus = -1;             // of a closed oriented manifold (summed over components), else -1
  std::size_t degenerate_triangles = 0;  // repeated vertex indices
};

/// Checks closedness, manifoldness, orientation, connected components and genus. Written by hand
/// on purpose: it is the independent oracle the mesh-producing code is tested against.
MeshTopology mesh_topology(const Mesh& mesh);

/// Signed volume (positive for an outward-oriented closed mesh).
double mesh_volume(const Mesh& mesh);

}  // namespace inkshape::core
