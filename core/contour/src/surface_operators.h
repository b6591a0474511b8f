#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "inkshape/core/contour/paneling.h"
#include "inkshape/core/contour/planar_triangulation.h"

// Discrete operators on the paneling in the drawing's metric (each surface triangle has the shape
// of its triangle in the plane), shared by the inflations.
namespace inkshape::core::surface_operators {

inline const Eigen::Vector2d& position(const PlanarTriangulation& t, const Paneling& p, int v) {
  return t.points[static_cast<std::size_t>(p.point[static_cast<std::size_t>(v)])];
}

/// The largest cotangent weight: an angle under 0.006 degrees (three contour points nearly in a
/// line, a hidden branch hugging its visible one) would otherwise give weights of 1e14, whose rows
/// no longer sum to zero in floating point and whose relaxation diverges (docs/contour_surfaces.md §5).
inline constexpr double kMaxCotangent = 1e4;

/// Every edge of the surface once, as (lower, higher) vertex, in ascending order.
inline std::vector<std::pair<int, int>> surface_edges(const Paneling& p) {
  std::vector<std::pair<int, int>> e;
  e.reserve(3 * p.triangles.size());
  for (const auto& t : p.triangles)
    for (int c = 0; c < 3; ++c) {
      const int a = t[static_cast<std::size_t>(c)], b = t[static_cast<std::size_t>((c + 1) % 3)];
      e.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return e;
}

/// How for_each_cotangent treats an obtuse angle's negative cotangent.
enum class Cotangents {
  exact,            // kept: the finite-element Laplacian, consistent on any triangulation
  clamped_at_zero,  // 0: an M-matrix (a maximum principle), as springs need
};

/// fn(face, i, j, corner_of_j, w) for both ends of every triangle's edges: w is half the
/// cotangent of the opposite angle, within +-kMaxCotangent, and not below 0 when clamped.
template <class Fn>
void for_each_cotangent(const PlanarTriangulation& t, const Paneling& p, Cotangents kind, Fn fn) {
  const double lowest = kind == Cotangents::exact ? -kMaxCotangent : 0.0;
  for (std::size_t f = 0; f < p.triangles.size(); ++f) {
    const auto& tri = p.triangles[f];
    for (int c = 0; c < 3; ++c) {
      const int ci = (c + 1) % 3, cj = (c + 2) % 3;
      const int i = tri[static_cast<std::size_t>(ci)], j = tri[static_cast<std::size_t>(cj)];
      const Eigen::Vector2d& pc = position(t, p, tri[static_cast<std::size_t>(c)]);
      const Eigen::Vector2d u = position(t, p, i) - pc, w = position(t, p, j) - pc;
      const double area2 = std::abs(u.x() * w.y() - u.y() * w.x());
      if (area2 <= 0) continue;
      const double cot = std::clamp(0.5 * u.dot(w) / area2, lowest, kMaxCotangent);
      fn(f, i, j, cj, cot);
      fn(f, j, i, ci, cot);
    }
  }
}

/// A surface triangle's area in the plane.
inline double triangle_area(const PlanarTriangulation& t, const Paneling& p, const std::array<int, 3>& tri) {
  const Eigen::Vector2d& a = position(t, p, tri[0]);
  const Eigen::Vector2d u = position(t, p, tri[1]) - a, w = position(t, p, tri[2]) - a;
  return std::abs(u.x() * w.y() - u.y() * w.x()) / 2.0;
}

/// A third of the area of every triangle around each vertex (the lumped mass).
inline std::vector<double> vertex_areas(const PlanarTriangulation& t, const Paneling& p) {
  std::vector<double> area(p.vertex_count(), 0.0);
  for (const auto& tri : p.triangles) {
    const double third = triangle_area(t, p, tri) / 3.0;
    for (int v : tri) area[static_cast<std::size_t>(v)] += third;
  }
  return area;
}

/// Per vertex, its connected component of the surface (a representative vertex's index).
inline std::vector<int> surface_components(const Paneling& p) {
  std::vector<int> parent(p.vertex_count());
  for (std::size_t v = 0; v < parent.size(); ++v) parent[v] = static_cast<int>(v);
  auto up = [&](int v) -> int& { return parent[static_cast<std::size_t>(v)]; };
  auto find = [&](int v) {
    while (up(v) != v) v = up(v) = up(up(v));  // path halving
    return v;
  };
  for (const auto& tri : p.triangles)
    for (int c = 1; c < 3; ++c) parent[static_cast<std::size_t>(find(tri[0]))] = find(tri[static_cast<std::size_t>(c)]);
  std::vector<int> out(parent.size());
  for (std::size_t v = 0; v < out.size(); ++v) out[v] = find(static_cast<int>(v));
  return out;
}

}  // namespace inkshape::core::surface_operators
