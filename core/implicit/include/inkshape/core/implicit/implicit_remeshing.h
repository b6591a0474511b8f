#pragma once

#include <cstddef>

#include "inkshape/core/geometry/mesh.h"
#include "inkshape/core/implicit/polygonizer.h"

namespace inkshape::core {

struct ImplicitRemeshOptions {
  /// Edge lengths (world units): the sizing field stays between these. Flat regions get the
  /// longest edges, tight curvature the shortest.
  double min_edge = 0.01;
  double max_edge = 0.1;
  /// The chord error (world units) the curvature sizing allows: an edge across curvature k gets
  /// the length sqrt(6 e / k - 3 e^2) (pmp-library's adaptive remeshing, Dunyach et al. 2013).
  double max_error = 0.002;
  int iterations = 2;  // split, collapse, flip, relax, project
  /// Vertices move out along their normal by the chords' mean inward error, at most this far (world
  /// units; 0: vertices stay on the zero set), so the mesh is not smaller than the surface.
  double max_offset = 0.0;
  /// Threads that project vertices onto the surface (0: one per core); the mesh does not depend
  /// on it. The field is then called from several threads at once.
  int threads = 0;
  /// Splitting stops once the mesh has this many triangles: a surface whose curvature the sizing
  /// misreads everywhere (a fit gone wrong) must not take minutes and gigabytes.
  std::size_t max_triangles = 400'000;
};

struct ImplicitRemeshing {
  Mesh mesh;
  bool remeshed = false;  // false: the input could not be remeshed (not a closed manifold) and is returned
  bool capped = false;    // splitting stopped at max_triangles: the sizing asked for more
  std::size_t field_evaluations = 0;
};

/// Remeshes a closed polygonization of `field`'s zero set into well-shaped triangles sized by the
/// surface's curvature, every vertex on the zero set (docs/implicit_surfaces.md §4): the
/// isotropic remeshing of Botsch and Kobbelt (2004): split long edges, collapse short ones, flip
/// toward valence 6, relax tangentially, with the target length of each edge from the sizing
/// field instead of one length, and every new or moved vertex projected onto the implicit along
/// its gradient (Newton steps) instead of onto the input mesh, so the input's slivers and its
/// lattice-sized chords leave no trace. Normals are the field's gradient; an input with one normal
/// per vertex is taken to be on the surface already (the polygonizer's).
ImplicitRemeshing remesh_on_implicit(const Mesh& mesh, const ScalarField& field, const ImplicitRemeshOptions& options);

}  // namespace inkshape::core
