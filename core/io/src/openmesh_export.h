#pragma once

#include <string>
#include <vector>

#include "inkshape/core/geometry/mesh.h"

namespace inkshape::core::detail {

/// Writes the meshes as one through OpenMesh's writer for `extension` (".ply" or ".stl", binary).
/// Throws ExportFailure when OpenMesh cannot write them.
std::string write_with_openmesh(const std::vector<Mesh>& meshes, const std::string& extension);

}  // namespace inkshape::core::detail
