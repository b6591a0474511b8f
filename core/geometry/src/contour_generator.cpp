#include "inkshape/core/geometry/contour_generator.h"

#include <set>
#include <utility>

namespace inkshape::core {

std::vector<SilhouettePoint> contour_generator(const Mesh& m, const View& view) {
  const Eigen::Vector3d eye = view.toward_eye();
  std::vector<SilhouettePoint> out;
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a > b) std::swap(a, b);
      const double da = m.normals[a].dot(eye), db = m.normals[b].dot(eye);
      if ((da < 0) == (db < 0) || !seen.insert({a, b}).second) continue;
      const double s = da / (da - db);
      out.push_back({m.positions[a] + s * (m.positions[b] - m.positions[a]),
                     (m.normals[a] + s * (m.normals[b] - m.normals[a])).normalized()});
    }
  return out;
}

}  // namespace inkshape::core
