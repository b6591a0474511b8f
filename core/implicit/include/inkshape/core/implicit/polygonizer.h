#pragma once

#include <cstddef>
#include <functional>
#include <span>

#include <Eigen/Core>

#include "inkshape/core/geometry/mesh.h"

namespace inkshape::core {

/// A scalar field with its gradient, negative inside. polygonize calls it from several threads at
/// once: it must be a pure function of its argument.
struct ScalarField {
  std::function<double(const Eigen::Vector3d&)> value;
  std::function<double(const Eigen::Vector3d&, Eigen::Vector3d&)> value_and_gradient;
};

struct PolygonizeOptions {
  double cell_size = 0.1;   // lattice spacing, world units
  int refine_steps = 12;    // at most this many root refinements along a lattice edge
  double tolerance = 1e-3;  // ... stopping within this fraction of a cell of the surface
  /// Threads that place the vertices on the surface (0: one per core; at most 8); the mesh does not
  /// depend on it. The field is then called from several threads at once.
  int threads = 0;
  std::size_t max_cells = 4'000'000;  // guard against runaway surfaces
  /// Cells are not visited outside this box (world units); empty box = no limit but max_cells.
  Eigen::Vector3d bounds_min = Eigen::Vector3d::Constant(-1e9);
  Eigen::Vector3d bounds_max = Eigen::Vector3d::Constant(1e9);
};

struct Polygonization {
  Mesh mesh;
  std::size_t cells_visited = 0;
  std::size_t field_evaluations = 0;
  bool reached_bounds = false;  // the surface left the box (or max_cells): the mesh is open there
  /// Seeds near which no cube showed a sign change: the surface there is thinner than a cell and
  /// was not meshed. The caller refines (polygonize_blob halves the cell).
  std::size_t missed_seeds = 0;
};

/// Polygonizes the zero set of `field` by continuation in the spirit of Bloomenthal's polygonizer
/// (seed [13], docs/implicit_surfaces.md §3): starting from the cubes around each seed point, only cubes the
/// surface passes through are visited, corner values and edge vertices are shared through hashes,
/// and each cube is split into the six tetrahedra of the Kuhn triangulation, which is consistent
/// across neighbouring cubes, so the result has no cracks and no ambiguous cases: for a regular
/// value it is a closed 2-manifold. Vertices are refined onto the surface along their lattice edge,
/// normals come from the gradient, and triangles face the side where the field is positive.
/// Every component whose seed's cube (or a neighbour) shows a sign change is found; seeds where
/// none does are counted in `missed_seeds`.
Polygonization polygonize(const ScalarField& field, std::span<const Eigen::Vector3d> seeds,
                          const PolygonizeOptions& options);

}  // namespace inkshape::core
