#include "inkshape/core/contour/energy_inflation.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "inkshape/core/contour/component_tilt.h"
#include "inkshape/core/contour/layer_offset.h"
#include "inkshape/core/contour/round_sections.h"
#include "inkshape/core/contour/stack_order.h"
#include "inkshape/core/sketch/errors.h"

#include "surface_operators.h"

namespace inkshape::core {

namespace {

/// The Dirichlet problems sum_j w_ij (x_i - x_j) = b_i on the vertices off the folds, one per
/// (source, boundary) pair, with the value at a fold vertex given per triangle corner; cotangent
/// weights as they are (the finite-element Laplacian). One factorization serves them all.
struct DirichletProblem {
  std::vector<double> source;                        // per vertex
  std::function<double(std::size_t, int)> boundary;  // (triangle, corner) -> value at a fold vertex
};
std::vector<std::vector<double>> solve_off_folds(const PlanarTriangulation& t, const Paneling& p,
                                                 const std::vector<DirichletProblem>& problems) {
  const std::size_t n = p.vertex_count();
  std::vector<int> unknown(n, -1);
  int m = 0;
  for (std::size_t v = 0; v < n; ++v)
    if (!p.on_fold[v]) unknown[v] = m++;
  std::vector<std::vector<double>> x(problems.size(), std::vector<double>(n, 0.0));
  if (m == 0) return x;
  std::vector<Eigen::Triplet<double>> a;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, static_cast<int>(problems.size()));
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t k = 0; k < problems.size(); ++k)
      if (unknown[v] >= 0) rhs(unknown[v], static_cast<int>(k)) = problems[k].source[v];
  surface_operators::for_each_cotangent(t, p, surface_operators::Cotangents::exact, [&](std::size_t f, int r, int o, int oc, double w) {
    const int row = unknown[static_cast<std::size_t>(r)];
    if (row < 0) return;
    a.emplace_back(row, row, w);
    const int col = unknown[static_cast<std::size_t>(o)];
    if (col >= 0)
      a.emplace_back(row, col, -w);
    else
      for (std::size_t k = 0; k < problems.size(); ++k)
        rhs(row, static_cast<int>(k)) += w * problems[k].boundary(f, oc);
  });
  Eigen::SparseMatrix<double> mat(m, m);
  mat.setFromTriplets(a.begin(), a.end());
  for (int i = 0; i < m; ++i) mat.coeffRef(i, i) += 1e-12;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(mat);
  if (solver.info() != Eigen::Success) throw NumericalFailure("inflate_energy: the Poisson system is singular");
  const Eigen::MatrixXd sol = solver.solve(rhs);
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t k = 0; k < problems.size(); ++k)
      if (unknown[v] >= 0) x[k][v] = sol(unknown[v], static_cast<int>(k));
  return x;
}

}  // namespace

InflationFields inflation_fields(const PlanarTriangulation& t, const Paneling& p, double inflation) {
  std::vector<double> source = surface_operators::vertex_areas(t, p);
  for (double& a : source) a *= 4.0 * inflation;
  const std::vector<double> zero(p.vertex_count(), 0.0);
  auto fields = solve_off_folds(
      t, p,
      {{source, [](std::size_t, int) { return 0.0; }},
       {zero, [&](std::size_t f, int c) { return double(p.corner_side[f][static_cast<std::size_t>(c)]); }}});
  InflationFields out{std::move(fields[0]), std::move(fields[1])};
  for (double& v : out.f) v = std::max(0.0, v);
  return out;
}

// Ours, after Monster Mash (docs/contour_surfaces.md §5); seed §3.7.2 for the role.
std::vector<double> inflate_energy(const PlanarTriangulation& t, const Paneling& p,
                                   const std::vector<double>& embedding, const EnergyInflationOptions& o) {
  InflationFields fields = inflation_fields(t, p, o.inflation);
  const std::vector<double> c =
      o.round_sections ? round_section_factors(t, p, fields.f) : std::vector<double>(p.vertex_count(), 1.0);
  std::vector<double> offset;  // the rings' planes at their sections' centres (component_tilt.h)
  const std::vector<ComponentTilt> tilts = o.tilt_rings ? ring_tilts(t, p, embedding) : std::vector<ComponentTilt>{};
  if (std::any_of(tilts.begin(), tilts.end(), [](const ComponentTilt& r) { return r.tilt_degrees > 0; })) {
    const std::vector<Eigen::Vector2d> centres = section_centres(t, p, fields.f, c, o.inflation);
    for (std::size_t v = 0; v < tilts.size(); ++v) offset.push_back(tilts[v].depth(centres[v]));
  }
  for (std::size_t v = 0; v < c.size(); ++v) fields.f[v] *= c[v];
  double height = 0;
  for (double f : fields.f) height = std::max(height, std::sqrt(f));
  if (height <= 0) throw NumericalFailure("inflate_energy: the drawing encloses no area");
  offset = layer_offset(t, p, embedding, {o.layer_step * height, o.folded_layer_step, o.offset_smoothing}, offset);
  std::vector<double> target(p.vertex_count());
  for (std::size_t v = 0; v < target.size(); ++v)
    target[v] = offset[v] + fields.s[v] * std::sqrt(fields.f[v]);
  StackOrderOptions order;
  order.min_gap = o.min_gap * height;
  return enforce_stack_order(p, target, order);
}

}  // namespace inkshape::core
