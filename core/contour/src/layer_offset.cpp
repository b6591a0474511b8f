#include "inkshape/core/contour/layer_offset.h"

#include <algorithm>

#include <Eigen/Sparse>
#include <Eigen/IterativeLinearSolvers>

#include "inkshape/core/sketch/errors.h"

#include "surface_operators.h"

namespace inkshape::core {

namespace {

/// Per vertex, its connected component of the surface.
std::vector<int> surface_components(const Paneling& p) {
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

}  // namespace

std::vector<double> layer_factors(const Paneling& p, double folded) {
  const std::vector<int> comp = surface_components(p);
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

/// One implicit step of heat flow on the offset, (D + reach L) g' = D g: L the graph Laplacian with
/// weights 1 / (each edge's length in the plane), D its diagonal (docs/contour_surfaces.md §5).
void smooth_offset(const PlanarTriangulation& t, const Paneling& p, std::vector<double>& g, double reach) {
  if (reach <= 0) return;
  const int n = static_cast<int>(g.size());
  std::vector<Eigen::Triplet<double>> a;
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
  for (const auto& [u, v] : surface_operators::surface_edges(p)) {
    const double w = 1.0 / std::max(1e-6, (surface_operators::position(t, p, u) - surface_operators::position(t, p, v)).norm());
    d[u] += w, d[v] += w;
    a.emplace_back(u, u, reach * w), a.emplace_back(v, v, reach * w);
    a.emplace_back(u, v, -reach * w), a.emplace_back(v, u, -reach * w);
  }
  for (int v = 0; v < n; ++v) a.emplace_back(v, v, d[v] + 1e-12);
  Eigen::SparseMatrix<double> m(n, n);
  m.setFromTriplets(a.begin(), a.end());
  const Eigen::VectorXd rhs = d.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(g.data(), n));
  // Conjugate gradients (Jacobi-preconditioned) from the unsmoothed offset: the matrix is symmetric
  // positive definite; about 150 iterations on the bean, 8 ms less than a factorization.
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg(m);
  cg.setTolerance(1e-7);
  const Eigen::VectorXd out = cg.solveWithGuess(rhs, Eigen::Map<const Eigen::VectorXd>(g.data(), n));
  if (cg.info() != Eigen::Success) throw NumericalFailure("layer_offset: the offset's smoothing did not converge");
  for (int v = 0; v < n; ++v) g[static_cast<std::size_t>(v)] = out[v];
}

}  // namespace

std::vector<double> layer_offset(const PlanarTriangulation& t, const Paneling& p, const std::vector<double>& embedding,
                                 const LayerOffsetOptions& o) {
  const std::vector<double> k = layer_factors(p, o.folded_factor);
  std::vector<double> g(p.vertex_count());
  for (std::size_t v = 0; v < g.size(); ++v) g[v] = o.step * k[v] * embedding[v];
  smooth_offset(t, p, g, o.smoothing);
  return g;
}

}  // namespace inkshape::core
