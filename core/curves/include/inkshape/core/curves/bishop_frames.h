#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace inkshape::core {

/// An orthonormal frame along a curve: the unit tangent and two normals, b2 = tangent x b1.
struct BishopFrame {
  Eigen::Vector3d tangent, b1, b2;
};

/// The Bishop frames of a polyline at its vertices (seed §5.1.3, after Bishop's "There is more
/// than one way to frame a curve"). b1 is carried along edge by edge: at each vertex it is turned by
/// the rotation that takes the previous edge direction to the next, about their cross product (the
/// identity for collinear edges), so it has no flips where the curvature vanishes, unlike Frenet's.
/// A vertex's frame sits half-way through its turn (its tangent bisects the two edges); the ends
/// take their edge's. `b1_start` (made orthogonal to the first edge) fixes the first frame; by
/// default it is the world axis least aligned with the first edge. Throws InvalidInput for fewer
/// than two points, a zero-length edge, or two consecutive edges in exactly opposite directions
/// (the rotation between them is undefined), naming the vertex.
std::vector<BishopFrame> bishop_frames(const std::vector<Eigen::Vector3d>& polyline,
                                       const std::optional<Eigen::Vector3d>& b1_start = std::nullopt);

}  // namespace inkshape::core
