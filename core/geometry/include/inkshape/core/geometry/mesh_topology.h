#pragma once

#include <cstddef>

#include "inkshape/core/geometry/mesh.h"

namespace inkshape::core {

/// What a mesh is, topologically: the invariants the tests and the report check.
struct MeshTopology {
  bool closed = false;    // every edge has exactly two faces
  bool manifold = false;  // ... and every vertex's faces form one fan
  bool oriented = false;  // the two faces of every edge traverse it in opposite directions
  int components = 0;
  int euler_characteristic = 0;
  int genus = -1;                        // of a closed oriented manifold (summed over components), else -1
  std::size_t degenerate_triangles = 0;  // repeated vertex indices
};

/// Checks closedness, manifoldness, orientation, connected components and genus. Written by hand
/// on purpose: it is the independent oracle the mesh-producing code is tested against.
MeshTopology mesh_topology(const Mesh& mesh);

}  // namespace inkshape::core
