#include "inkshape/core/contour/layer_offset.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "inkshape/core/sketch/errors.h"

#include "surface_operators.h"

namespace inkshape::core {

std::vector<double> layer_factors(const Paneling& p, double folded) {
  const std::vector<int> comp = surface_operators::surface_components(p);
  std::vector<int> sheet(p.vertex_count(), -1);
  for (std::size_t f = 0; f < p.triangles.size(); ++f)
    for (int v : p.triangles[f]) sheet[static_cast<std::size_t>(v)] = p.triangle_sheet[f];
  std::vector<char> self(p.vertex_count(), 0);
  for (const auto& [a, b] : p.order) {
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    if (sheet[ua] % 2 == 1 && sheet[ub] % 2 == 0 && comp[ua] == comp[ub] && !p.on_contour[ua] && !p.on_contour[ub])
      self[static_cast<std::size_t>(comp[ua])] = 1;
  }
  std::vector<double> k(p.vertex_count());
  for (std::size_t v = 0; v < k.size(); ++v) k[v] = self[static_cast<std::size_t>(comp[v])] ? folded : 1.0;
  return k;
}

namespace {

/// One implicit step of heat flow with the finite-element operators, (M + t K) g' = M g: M the
/// lumped mass, K the cotangent stiffness in the plane's metric, t = (reach * spacing)^2
/// (docs/contour_surfaces.md §5). K is consistent on any triangulation (K g = 0 for an affine g), so
/// the flow smooths the embedding's kinks and adds no bumps of its own where the triangles change
/// size, as the rows beside the contours make them.
void smooth_offset(const PlanarTriangulation& t, const Paneling& p, std::vector<double>& g, double reach) {
  if (reach <= 0) return;
  const int n = static_cast<int>(g.size());
  const double time = reach * reach * t.spacing_px * t.spacing_px;
  const std::vector<double> mass = surface_operators::vertex_areas(t, p);
  std::vector<Eigen::Triplet<double>> a;
  surface_operators::for_each_cotangent(t, p, surface_operators::Cotangents::exact,
                                        [&](std::size_t, int r, int o, int, double w) {
                                          a.emplace_back(r, r, time * w), a.emplace_back(r, o, -time * w);
                                        });
  Eigen::VectorXd rhs(n);
  for (int v = 0; v < n; ++v) {
    const double m = std::max(mass[static_cast<std::size_t>(v)], 1e-12);
    a.emplace_back(v, v, m);
    rhs[v] = m * g[static_cast<std::size_t>(v)];
  }
  Eigen::SparseMatrix<double> m(n, n);
  m.setFromTriplets(a.begin(), a.end());
  // Symmetric positive definite (K is positive semidefinite, M positive). A factorization: 6 ms on
  // the bean, where conjugate gradients took 300-400 iterations and 15 ms.
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(m);
  if (solver.info() != Eigen::Success) throw NumericalFailure("layer_offset: the offset's smoothing is singular");
  const Eigen::VectorXd out = solver.solve(rhs);
  for (int v = 0; v < n; ++v) {
    if (!std::isfinite(out[v])) throw NumericalFailure("layer_offset: the offset's smoothing is not finite");
    g[static_cast<std::size_t>(v)] = out[v];
  }
}

}  // namespace

std::vector<double> layer_offset(const PlanarTriangulation& t, const Paneling& p, const std::vector<double>& embedding,
                                 const LayerOffsetOptions& o, const std::vector<double>& base) {
  const std::vector<double> k = layer_factors(p, o.folded_factor);
  std::vector<double> g(p.vertex_count());
  for (std::size_t v = 0; v < g.size(); ++v) g[v] = o.step * k[v] * embedding[v] + (base.empty() ? 0.0 : base[v]);
  smooth_offset(t, p, g, o.smoothing);
  return g;
}

}  // namespace inkshape::core
