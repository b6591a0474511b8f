#pragma once

#include <string>

#include "inkshape/core/scene/scene.h"

namespace inkshape::core {

enum class MeshFormat { obj, ply, stl, glb };

/// The format a file name asks for (.obj, .ply, .stl, .glb). Throws InvalidInput for others.
MeshFormat mesh_format_for(const std::string& path);

/// The name the exports give a part, "part<id>_<name>" with spaces and parentheses made '_' (OBJ
/// groups and glTF nodes); viewers get it too, so that an object is called the same everywhere.
std::string export_name(const Part& part);

/// The scene as a file's bytes, in world units (docs/coordinates.md), so that a mesh seen from
/// +z lies over the drawing. OBJ: one group per part (written by hand: OpenMesh's writer has no
/// groups). PLY (binary) and STL (binary): every part in one mesh, through OpenMesh's writers.
/// glb: one glTF node per part carrying its local transform, nested as the hierarchy, through
/// tinygltf. Throws InvalidOperation for an empty scene, ExportFailure when a writer fails.
std::string export_scene(const Scene& scene, MeshFormat format);

}  // namespace inkshape::core
