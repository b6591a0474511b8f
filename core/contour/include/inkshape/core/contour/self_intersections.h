#pragma once

#include <cstddef>

#include "inkshape/core/geometry/mesh.h"

namespace inkshape::core {

/// The pairs of triangles of a mesh that intersect other than in a shared vertex or edge (CGAL's
/// Polygon Mesh Processing, with exact predicates): an independent check of the stack order.
std::size_t count_self_intersections(const Mesh& mesh);

}  // namespace inkshape::core
