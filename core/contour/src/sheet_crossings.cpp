#include "inkshape/core/contour/sheet_crossings.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <vector>

namespace inkshape::core {

namespace {

/// The planar points of a mesh: vertices with the same x and y are over the same point.
std::vector<int> planar_points(const Mesh& m) {
  std::map<std::pair<double, double>, int> id;
  std::vector<int> out;
  for (const Eigen::Vector3d& p : m.positions)
    out.push_back(id.emplace(std::pair{p.x(), p.y()}, static_cast<int>(id.size())).first->second);
  return out;
}

/// The sign of a depth difference, 0 where it is too small to order.
int order(double d) { return d > 1e-12 ? 1 : (d < -1e-12 ? -1 : 0); }

/// Elements over one planar element (k points): each as its surface vertices in the order of those
/// points. Two cross unless their depths differ with one strict sign at every point where they do
/// not share a vertex (and they share fewer than k).
std::size_t crossings(const Mesh& m, const std::vector<std::vector<std::uint32_t>>& over) {
  std::size_t n = 0;
  for (std::size_t a = 0; a < over.size(); ++a)
    for (std::size_t b = a + 1; b < over.size(); ++b) {
      int sign = 0, shared = 0;
      bool crossed = false;
      for (std::size_t k = 0; k < over[a].size() && !crossed; ++k) {
        if (over[a][k] == over[b][k]) {
          ++shared;
          continue;
        }
        const int s = order(m.positions[over[a][k]].z() - m.positions[over[b][k]].z());
        crossed = s == 0 || (sign != 0 && s != sign);
        sign = s;
      }
      n += crossed || shared == static_cast<int>(over[a].size());
    }
  return n;
}

/// The surface elements with k corners grouped by the planar points under them (sorted), each
/// listed in that order.
template <std::size_t K>
std::map<std::array<int, K>, std::vector<std::vector<std::uint32_t>>> grouped(
    const std::vector<int>& point, const std::vector<std::array<std::uint32_t, K>>& elements) {
  std::map<std::array<int, K>, std::vector<std::vector<std::uint32_t>>> out;
  for (const auto& e : elements) {
    std::array<std::uint32_t, K> v = e;
    std::sort(v.begin(), v.end(), [&](std::uint32_t a, std::uint32_t b) { return point[a] < point[b]; });
    std::array<int, K> key;
    for (std::size_t k = 0; k < K; ++k) key[k] = point[v[k]];
    out[key].emplace_back(v.begin(), v.end());
  }
  return out;
}

}  // namespace

// docs/contour_surfaces.md §5.
std::size_t count_sheet_crossings(const Mesh& m) {
  const std::vector<int> point = planar_points(m);
  std::set<std::array<std::uint32_t, 2>> unique;
  for (const auto& t : m.triangles)
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t a = t[static_cast<std::size_t>(c)], b = t[static_cast<std::size_t>((c + 1) % 3)];
      unique.insert({std::min(a, b), std::max(a, b)});
    }
  const std::vector<std::array<std::uint32_t, 2>> edges(unique.begin(), unique.end());
  std::vector<std::array<std::uint32_t, 1>> vertices;
  for (std::uint32_t v = 0; v < m.positions.size(); ++v) vertices.push_back({v});
  std::size_t n = 0;
  for (const auto& [key, over] : grouped<3>(point, m.triangles)) n += crossings(m, over);
  for (const auto& [key, over] : grouped<2>(point, edges)) n += crossings(m, over);
  for (const auto& [key, over] : grouped<1>(point, vertices)) n += crossings(m, over);
  return n;
}

}  // namespace inkshape::core
