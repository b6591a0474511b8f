#pragma once

#include <vector>

#include "inkshape/core/scene/scene.h"

namespace inkshape::core {

/// Seed §4.3.2 "symmetrize": every child of `parent` (with its descendants) gets a mirror copy
/// about the parent's plane of symmetry. With M the reflection (I - 2nn^T) in the parent's frame,
/// a child at (Rot, Tr) gets (M Rot M, Flip(Tr)) — the rotation about Flip(axis) by -angle of the
/// seed — and its geometry is mirrored by M (centres reflected, §4.2, and mesh triangles turned
/// over so they still face out). Children centred on the plane (within 5 % of their width) are
/// their own mirror images and are not copied. Returns the ids of the new top-level copies.
/// Throws InvalidOperation when the parent has no children off its plane.
std::vector<PartId> symmetrize(Scene& scene, PartId parent);

}  // namespace inkshape::core
