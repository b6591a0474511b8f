#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "inkshape/core/geometry/mesh.h"

namespace inkshape::core {

struct SurfaceRemeshingOptions {
  double target_edge = 0;  // world units; 0: the mean length of the protected edges
  int iterations = 3;
};

/// What remesh_surface did.
struct SurfaceRemeshing {
  Mesh mesh;
  bool remeshed = false;  // false: the result would have intersected itself, so the input is kept
  std::size_t self_intersections = 0;
};

/// Isotropic remeshing (seed §3.7.1, after Kobbelt and Botsch; CGAL's Polygon Mesh Processing) of a
/// closed mesh with the given edges (the contour generator) protected: they are neither split,
/// collapsed nor moved, so the silhouette stays the drawing's. New vertices are projected onto the
/// input surface. The inflated heights are steep at folds (sqrt(f) rises vertically), which
/// stretches the plane's triangles there; remeshing in 3D evens them out. The result is checked
/// with count_self_intersections and the input kept if it fails.
SurfaceRemeshing remesh_surface(const Mesh& mesh, const std::vector<std::pair<int, int>>& protected_edges,
                                const SurfaceRemeshingOptions& options = {});

}  // namespace inkshape::core
