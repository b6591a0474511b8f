#pragma once

// Triangle shape for tests and measurements: the share of a mesh's triangles with an angle under a
// bound (in 3D).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "inkshape/core/geometry/mesh.h"

namespace inkshape::core::test_fixtures {

inline double share_with_angle_under(const Mesh& m, double degrees) {
  std::size_t n = 0;
  for (const auto& t : m.triangles)
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d u = m.positions[t[(c + 1) % 3]] - m.positions[t[c]];
      const Eigen::Vector3d w = m.positions[t[(c + 2) % 3]] - m.positions[t[c]];
      if (std::acos(std::clamp(u.normalized().dot(w.normalized()), -1.0, 1.0)) < degrees * M_PI / 180) {
        ++n;
        break;
      }
    }
  return m.triangles.empty() ? 0.0 : static_cast<double>(n) / static_cast<double>(m.triangles.size());
}

}  // namespace inkshape::core::test_fixtures
