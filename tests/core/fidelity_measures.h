#pragma once

// How close a surface comes to a true one, and how smooth it is (the contour-fidelity issue):
// distances between the two surfaces both ways after the best shift in depth (which a drawing
// cannot tell), as mean and 95th percentile; the dihedral angles at the mesh's edges.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace inkshape::core::fidelity {

/// Nearest points of a point set by a uniform grid, searched ring by ring.
class NearestPoints {
 public:
  NearestPoints(const std::vector<Eigen::Vector3d>& points, double cell) : points_(points), cell_(cell) {
    for (std::size_t i = 0; i < points.size(); ++i) grid_[key(cellof(points[i]))].push_back(i);
  }
  const Eigen::Vector3d& nearest(const Eigen::Vector3d& p) const {
    const Eigen::Vector3i c = cellof(p);
    std::size_t best = 0;
    double d2 = 1e300;
    for (int r = 0; r < 64; ++r) {
      // The cells of the shell at Chebyshev distance r only: its faces, not the whole cube.
      for (int x = -r; x <= r; ++x)
        for (int y = -r; y <= r; ++y) {
          const bool side = std::max(std::abs(x), std::abs(y)) == r;
          for (int z = -r; z <= r; z += side || z == r ? 1 : 2 * r) {
            const auto it = grid_.find(key(c + Eigen::Vector3i(x, y, z)));
            if (it == grid_.end()) continue;
            for (std::size_t i : it->second)
              if ((points_[i] - p).squaredNorm() < d2) d2 = (points_[i] - p).squaredNorm(), best = i;
          }
        }
      if (d2 < (r * cell_) * (r * cell_)) break;
    }
    return points_[best];
  }

 private:
  Eigen::Vector3i cellof(const Eigen::Vector3d& p) const { return (p / cell_).array().floor().cast<int>(); }
  static long long key(const Eigen::Vector3i& c) {
    return (static_cast<long long>(c.x()) * 73856093LL) ^ (static_cast<long long>(c.y()) * 19349663LL) ^
           (static_cast<long long>(c.z()) * 83492791LL);
  }
  const std::vector<Eigen::Vector3d>& points_;
  double cell_;
  std::unordered_map<long long, std::vector<std::size_t>> grid_;
};

/// Distances between two surfaces (their vertices, nearest to nearest, both ways), after the best
/// shift of `ours` in depth, over `width`.
struct SurfaceDistance {
  double mean = 0, p95 = 0, shift = 0;
};
inline SurfaceDistance surface_distance(std::vector<Eigen::Vector3d> ours, const std::vector<Eigen::Vector3d>& truth,
                                        double width) {
  const NearestPoints near_truth(truth, 0.05);
  double dz = 0;
  for (int i = 0; i < 5; ++i) {  // the depth shift that centres our points on their nearest true ones
    double step = 0;
    for (const auto& p : ours) step += near_truth.nearest(p + Eigen::Vector3d(0, 0, dz)).z() - (p.z() + dz);
    dz += step / static_cast<double>(ours.size());
  }
  for (auto& p : ours) p.z() += dz;
  const NearestPoints near_ours(ours, 0.05);
  std::vector<double> d;
  for (const auto& p : ours) d.push_back((near_truth.nearest(p) - p).norm());
  for (const auto& p : truth) d.push_back((near_ours.nearest(p) - p).norm());
  double sum = 0;
  for (double v : d) sum += v;
  std::sort(d.begin(), d.end());
  return {sum / static_cast<double>(d.size()) / width, d[d.size() * 95 / 100] / width, dz};
}

/// fn(edge, degrees) for every edge of a closed mesh: the angle between the normals of its two
/// triangles, the edge as its (lower, higher) vertex. Triangles are three vertex indices of any
/// integer type.
template <class Triangle, class Fn>
void for_each_dihedral_angle(const std::vector<Eigen::Vector3d>& p, const std::vector<Triangle>& t, Fn fn) {
  std::map<std::pair<int, int>, Eigen::Vector3d> first;
  for (const auto& tri : t) {
    const Eigen::Vector3d n = (p[tri[1]] - p[tri[0]]).cross(p[tri[2]] - p[tri[0]]).normalized();
    for (int c = 0; c < 3; ++c) {
      const int a = static_cast<int>(tri[c]), b = static_cast<int>(tri[(c + 1) % 3]);
      const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
      const auto it = first.find(key);
      if (it == first.end()) {
        first.emplace(key, n);
        continue;
      }
      fn(key, std::acos(std::clamp(it->second.dot(n), -1.0, 1.0)) * 180 / M_PI);
      first.erase(it);
    }
  }
}

/// The dihedral angles of a closed mesh's edges (degrees).
template <class Triangle>
std::vector<double> dihedral_angles(const std::vector<Eigen::Vector3d>& p, const std::vector<Triangle>& t) {
  std::vector<double> out;
  for_each_dihedral_angle(p, t, [&](const std::pair<int, int>&, double angle) { out.push_back(angle); });
  return out;
}

/// The edges of a closed mesh whose dihedral angle exceeds `degrees`, as vertex pairs.
template <class Triangle>
std::vector<std::pair<int, int>> bent_edges(const std::vector<Eigen::Vector3d>& p, const std::vector<Triangle>& t,
                                            double degrees) {
  std::vector<std::pair<int, int>> out;
  for_each_dihedral_angle(p, t, [&](const std::pair<int, int>& e, double angle) {
    if (angle > degrees) out.push_back(e);
  });
  return out;
}

struct Bending {
  double over_20 = 0, max = 0, p99 = 0;  // share of edges over 20 degrees, the largest, the 99th percentile
};
inline Bending bending(std::vector<double> angles) {
  if (angles.empty()) return {};
  std::sort(angles.begin(), angles.end());
  Bending b;
  b.max = angles.back();
  b.p99 = angles[angles.size() * 99 / 100];
  b.over_20 = static_cast<double>(angles.end() - std::upper_bound(angles.begin(), angles.end(), 20.0)) /
              static_cast<double>(angles.size());
  return b;
}

}  // namespace inkshape::core::fidelity
