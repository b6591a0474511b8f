#pragma once

#include <cstddef>

#include "inkshape/core/geometry/mesh.h"

namespace inkshape::core {

/// Where the sheets of a surface over one planar triangulation pass through each other
/// (docs/contour_surfaces.md §5, "No self-intersections"): a contour surface before remeshing has
/// every vertex exactly over a point of the drawing's triangulation, and only its depth free. Two
/// triangles over the same planar triangle meet where the difference of their depths, linear over
/// it, vanishes; two over neighbouring planar triangles can meet only over their shared edge or
/// point. So the surface is free of self-intersections exactly when the depths of the triangles,
/// edges and vertices over each planar triangle, edge and point are strictly ordered apart from
/// the vertices and edges they share. Counts the pairs that are not: an independent check of the
/// stack order, from the mesh alone, that runs in linear time (CGAL's takes 15-27 ms on a bean or a
/// torus). Meaningless for a mesh whose vertices do not lie over a planar triangulation.
std::size_t count_sheet_crossings(const Mesh& mesh);

}  // namespace inkshape::core
