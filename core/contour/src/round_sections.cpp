#include "inkshape/core/contour/round_sections.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "surface_operators.h"

namespace inkshape::core {

namespace {

using Gradients = std::vector<Eigen::Vector2d>;

/// The gradient of the linear interpolant of `value` over every surface triangle (in the plane).
Gradients triangle_gradients(const PlanarTriangulation& t, const Paneling& p, const std::vector<double>& value) {
  Gradients g(p.triangles.size(), Eigen::Vector2d::Zero());
  for (std::size_t f = 0; f < p.triangles.size(); ++f) {
    const auto& tri = p.triangles[f];
    const Eigen::Vector2d& a = surface_operators::position(t, p, tri[0]);
    Eigen::Matrix2d e;
    e.row(0) = (surface_operators::position(t, p, tri[1]) - a).transpose();
    e.row(1) = (surface_operators::position(t, p, tri[2]) - a).transpose();
    if (std::abs(e.determinant()) < 1e-12) continue;
    const auto v = [&](int c) { return value[static_cast<std::size_t>(tri[static_cast<std::size_t>(c)])]; };
    g[f] = e.inverse() * Eigen::Vector2d(v(1) - v(0), v(2) - v(0));
  }
  return g;
}

/// Area-weighted averages of per-triangle gradients at every vertex.
Gradients vertex_gradients(const PlanarTriangulation& t, const Paneling& p, const Gradients& per_triangle) {
  Gradients g(p.vertex_count(), Eigen::Vector2d::Zero());
  std::vector<double> w(p.vertex_count(), 0.0);
  for (std::size_t f = 0; f < p.triangles.size(); ++f) {
    const double area = surface_operators::triangle_area(t, p, p.triangles[f]);
    for (int v : p.triangles[f]) g[static_cast<std::size_t>(v)] += area * per_triangle[f], w[static_cast<std::size_t>(v)] += area;
  }
  for (std::size_t v = 0; v < g.size(); ++v)
    if (w[v] > 0) g[v] /= w[v];
  return g;
}

/// B^2/A^2 at every vertex: the ratio of the Hessian's eigenvalues, the smaller in size over the
/// larger, in [0, 1] (1 where f is not concave).
std::vector<double> hessian_ratios(const PlanarTriangulation& t, const Paneling& p, const std::vector<double>& f) {
  const Gradients g = vertex_gradients(t, p, triangle_gradients(t, p, f));
  std::vector<double> gx(g.size()), gy(g.size());
  for (std::size_t v = 0; v < g.size(); ++v) gx[v] = g[v].x(), gy[v] = g[v].y();
  const Gradients hx = vertex_gradients(t, p, triangle_gradients(t, p, gx));
  const Gradients hy = vertex_gradients(t, p, triangle_gradients(t, p, gy));
  std::vector<double> ratio(g.size(), 1.0);
  for (std::size_t v = 0; v < g.size(); ++v) {
    Eigen::Matrix2d h;
    h << hx[v].x(), 0.5 * (hx[v].y() + hy[v].x()), 0.5 * (hx[v].y() + hy[v].x()), hy[v].y();
    const Eigen::Vector2d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(h, Eigen::EigenvaluesOnly).eigenvalues();
    if (l[0] < 0) ratio[v] = std::clamp(l[1] / l[0], 0.0, 1.0);
  }
  return ratio;
}

}  // namespace

std::vector<double> round_section_factors(const PlanarTriangulation& t, const Paneling& p, const std::vector<double>& f,
                                          const RoundSectionOptions& o) {
  std::vector<double> ratio = hessian_ratios(t, p, f);
  const std::vector<double> area = surface_operators::vertex_areas(t, p);
  std::vector<double> weight(ratio.size());
  for (std::size_t v = 0; v < ratio.size(); ++v) weight[v] = area[v] * std::max(0.0, f[v]) + 1e-12;
  for (int pass = 0; pass < o.smoothing_passes; ++pass) {
    std::vector<double> sum(ratio.size()), total(ratio.size());
    for (std::size_t v = 0; v < ratio.size(); ++v) sum[v] = weight[v] * ratio[v], total[v] = weight[v];
    for (const auto& tri : p.triangles)
      for (int c = 0; c < 3; ++c) {
        const auto a = static_cast<std::size_t>(tri[static_cast<std::size_t>(c)]);
        const auto b = static_cast<std::size_t>(tri[static_cast<std::size_t>((c + 1) % 3)]);
        sum[a] += weight[b] * ratio[b], total[a] += weight[b];
        sum[b] += weight[a] * ratio[a], total[b] += weight[a];
      }
    for (std::size_t v = 0; v < ratio.size(); ++v) ratio[v] = sum[v] / total[v];
  }
  for (double& r : ratio) r = 0.5 * (1.0 + r);
  return ratio;
}

std::vector<Eigen::Vector2d> section_centres(const PlanarTriangulation& t, const Paneling& p, const std::vector<double>& f,
                                             const std::vector<double>& c, double inflation) {
  std::vector<Eigen::Vector2d> out = vertex_gradients(t, p, triangle_gradients(t, p, f));
  for (std::size_t v = 0; v < out.size(); ++v)
    out[v] = surface_operators::position(t, p, static_cast<int>(v)) + c[v] * out[v] / (2 * inflation);
  return out;
}

}  // namespace inkshape::core
