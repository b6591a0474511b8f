#include "inkshape/core/contour/energy_inflation.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "inkshape/core/contour/stack_order.h"
#include "inkshape/core/sketch/errors.h"

#include "surface_operators.h"

namespace inkshape::core {

namespace {

/// The Dirichlet problem sum_j w_ij (x_i - x_j) = b_i on the vertices off the folds, with the value
/// at a fold vertex given per triangle corner (`boundary`), cotangent weights clamped at 0.
std::vector<double> solve_off_folds(const PlanarTriangulation& t, const Paneling& p, const std::vector<double>& b,
                                    const std::function<double(std::size_t, int)>& boundary) {
  const std::size_t n = p.vertex_count();
  std::vector<int> unknown(n, -1);
  int m = 0;
  for (std::size_t v = 0; v < n; ++v)
    if (!p.on_fold[v]) unknown[v] = m++;
  std::vector<double> x(n, 0.0);
  if (m == 0) return x;
  std::vector<Eigen::Triplet<double>> a;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m);
  for (int v = 0; v < static_cast<int>(n); ++v)
    if (unknown[static_cast<std::size_t>(v)] >= 0)
      rhs[unknown[static_cast<std::size_t>(v)]] = b[static_cast<std::size_t>(v)];
  surface_operators::for_each_cotangent(t, p, [&](std::size_t f, int r, int o, int oc, double w) {
    const int row = unknown[static_cast<std::size_t>(r)];
    if (row < 0) return;
    a.emplace_back(row, row, w);
    const int col = unknown[static_cast<std::size_t>(o)];
    if (col >= 0)
      a.emplace_back(row, col, -w);
    else
      rhs[row] += w * boundary(f, oc);
  });
  Eigen::SparseMatrix<double> mat(m, m);
  mat.setFromTriplets(a.begin(), a.end());
  for (int i = 0; i < m; ++i) mat.coeffRef(i, i) += 1e-12;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(mat);
  if (solver.info() != Eigen::Success) throw NumericalFailure("inflate_energy: the Poisson system is singular");
  const Eigen::VectorXd sol = solver.solve(rhs);
  for (std::size_t v = 0; v < n; ++v)
    if (unknown[v] >= 0) x[v] = sol[unknown[v]];
  return x;
}

}  // namespace

InflationFields inflation_fields(const PlanarTriangulation& t, const Paneling& p, double inflation) {
  InflationFields out;
  std::vector<double> source = surface_operators::vertex_areas(t, p);
  for (double& a : source) a *= 4.0 * inflation;
  out.f = solve_off_folds(t, p, source, [](std::size_t, int) { return 0.0; });
  for (double& v : out.f) v = std::max(0.0, v);
  const std::vector<double> zero(p.vertex_count(), 0.0);
  out.s = solve_off_folds(t, p, zero,
                          [&](std::size_t f, int c) { return double(p.corner_side[f][static_cast<std::size_t>(c)]); });
  return out;
}

// Ours, after Monster Mash (docs/contour_labels.md §3); seed §3.7.2 for the role.
std::vector<double> inflate_energy(const PlanarTriangulation& t, const Paneling& p,
                                   const std::vector<double>& embedding, const EnergyInflationOptions& o) {
  const InflationFields fields = inflation_fields(t, p, o.inflation);
  double height = 0;
  for (double f : fields.f) height = std::max(height, std::sqrt(f));
  if (height <= 0) throw NumericalFailure("inflate_energy: the drawing encloses no area");
  std::vector<double> target(p.vertex_count());
  for (std::size_t v = 0; v < target.size(); ++v)
    target[v] = o.layer_step * height * embedding[v] + fields.s[v] * std::sqrt(fields.f[v]);
  StackOrderOptions order;
  order.min_gap = o.min_gap * height;
  return enforce_stack_order(p, target, order);
}

}  // namespace inkshape::core
