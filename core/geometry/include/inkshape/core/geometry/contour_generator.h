#pragma once

#include <vector>

#include <Eigen/Core>

#include "inkshape/core/geometry/mesh.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

/// Points of a world mesh's contour generator in a view (where the normal turns from facing the
/// eye to facing away), with their normals.
struct SilhouettePoint {
  Eigen::Vector3d position;
  Eigen::Vector3d normal;
};
std::vector<SilhouettePoint> contour_generator(const Mesh& world_mesh, const View& view);

}  // namespace inkshape::core
