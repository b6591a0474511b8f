#include "inkshape/core/contour/mass_spring_inflation.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "inkshape/core/contour/energy_inflation.h"
#include "inkshape/core/contour/stack_order.h"
#include "inkshape/core/sketch/errors.h"

#include "surface_operators.h"

namespace inkshape::core {

namespace {

/// Taubin's lambda|mu smoothing of the depths (seed §3.7.1, Taubin 1995) with uniform weights;
/// fold (silhouette) vertices are left where they are.
void taubin_smooth(const Paneling& p, std::vector<double>& z, const MassSpringInflationOptions& o) {
  std::vector<std::vector<int>> nb(p.vertex_count());
  std::set<std::pair<int, int>> edges;
  for (const auto& t : p.triangles)
    for (int c = 0; c < 3; ++c) {
      const int a = t[static_cast<std::size_t>(c)], b = t[static_cast<std::size_t>((c + 1) % 3)];
      if (edges.insert({std::min(a, b), std::max(a, b)}).second) {
        nb[static_cast<std::size_t>(a)].push_back(b);
        nb[static_cast<std::size_t>(b)].push_back(a);
      }
    }
  for (int pass = 0; pass < 2 * o.smoothing_passes; ++pass) {
    const double factor = pass % 2 == 0 ? o.lambda : o.mu;
    std::vector<double> next = z;
    for (std::size_t v = 0; v < z.size(); ++v) {
      if (p.on_fold[v] || nb[v].empty()) continue;
      double mean = 0;
      for (int w : nb[v]) mean += z[static_cast<std::size_t>(w)];
      next[v] = z[v] + factor * (mean / static_cast<double>(nb[v].size()) - z[v]);
    }
    z.swap(next);
  }
}

}  // namespace

// seed §3.7.1.
std::vector<double> inflate_mass_spring(const PlanarTriangulation& t, const Paneling& p,
                                        const std::vector<double>& embedding, const MassSpringInflationOptions& o) {
  const std::size_t n = p.vertex_count();
  double height = 0;
  for (double f : inflation_fields(t, p, 1.0).f) height = std::max(height, std::sqrt(f));
  if (height <= 0) throw NumericalFailure("inflate_mass_spring: the drawing encloses no area");
  std::vector<double> z(n);
  for (std::size_t v = 0; v < n; ++v) z[v] = o.layer_step * height * embedding[v];
  taubin_smooth(p, z, o);
  // Springs (cotangent-weighted lengths) and pressure: each triangle pushes its corners along its
  // outward normal, whose z is +1 on even sheets and -1 on odd ones, by its projected area over 3.
  // Scaled so that a disc of radius r rises to r at its centre at equilibrium.
  std::vector<Eigen::Triplet<double>> lap;
  surface_operators::for_each_cotangent(t, p, surface_operators::Cotangents::clamped_at_zero, [&](std::size_t, int i, int j, int, double w) {
    lap.emplace_back(i, i, o.length * w);
    lap.emplace_back(i, j, -o.length * w);
  });
  const std::vector<double> area = surface_operators::vertex_areas(t, p);
  Eigen::VectorXd push = Eigen::VectorXd::Zero(static_cast<int>(n));
  for (std::size_t f = 0; f < p.triangles.size(); ++f) {
    const double sign = p.triangle_sheet[f] % 2 == 0 ? 1.0 : -1.0;
    const auto& tri = p.triangles[f];
    const double third = surface_operators::triangle_area(t, p, tri) / 3.0;
    for (int v : tri) push[v] += sign * third * 4.0 * o.pressure * o.length / height;
  }
  // Relaxation by implicit (backward Euler) steps, mass = area. Ordering springs C e^(1 - d) between
  // stack neighbours would be far stiffer than this step allows explicitly; the stack order is kept
  // afterwards by enforce_stack_order's inequality constraints instead.
  const double tau = 40.0 * height * height, gap = o.min_gap * height;
  Eigen::SparseMatrix<double> m(static_cast<int>(n), static_cast<int>(n));
  m.setFromTriplets(lap.begin(), lap.end());
  for (std::size_t v = 0; v < n; ++v) m.coeffRef(static_cast<int>(v), static_cast<int>(v)) += area[v] / tau;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(m);
  if (solver.info() != Eigen::Success) throw NumericalFailure("inflate_mass_spring: the spring system is singular");
  Eigen::VectorXd zv = Eigen::Map<Eigen::VectorXd>(z.data(), static_cast<int>(n));
  for (int step = 0; step < o.steps; ++step) {
    Eigen::VectorXd rhs = push;
    for (std::size_t v = 0; v < n; ++v) rhs[static_cast<int>(v)] += area[v] / tau * zv[static_cast<int>(v)];
    const Eigen::VectorXd next = solver.solve(rhs);
    const double change = (next - zv).cwiseAbs().maxCoeff();
    zv = next;
    if (change < 1e-4 * height) break;
  }
  // The step is implicit and its system positive definite, so the relaxation cannot grow; a
  // solve that lost that in floating point is an error, not a surface.
  if (!zv.allFinite()) throw NumericalFailure("inflate_mass_spring: the relaxation diverged (a depth is not finite)");
  if (zv.cwiseAbs().maxCoeff() > 50 * height)
    throw NumericalFailure("inflate_mass_spring: the relaxation diverged (depths reached " +
                           std::to_string(std::lround(zv.cwiseAbs().maxCoeff())) + " px over a drawing " +
                           std::to_string(std::lround(height)) + " px thick)");
  StackOrderOptions order;
  order.min_gap = gap;
  return enforce_stack_order(p, {zv.data(), zv.data() + n}, order);
}

}  // namespace inkshape::core
