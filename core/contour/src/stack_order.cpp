#include "inkshape/core/contour/stack_order.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "inkshape/core/sketch/errors.h"

#include "surface_operators.h"

namespace inkshape::core {

std::vector<double> enforce_stack_order(const Paneling& p, const std::vector<double>& target,
                                        const StackOrderOptions& o) {
  const int n = static_cast<int>(p.vertex_count());
  const Eigen::Map<const Eigen::VectorXd> t(target.data(), n);
  std::vector<Eigen::Triplet<double>> base;
  for (int v = 0; v < n; ++v) base.emplace_back(v, v, o.anchor);
  for (const auto& [a, b] : surface_operators::surface_edges(p)) {
    base.emplace_back(a, a, 1.0), base.emplace_back(b, b, 1.0);
    base.emplace_back(a, b, -1.0), base.emplace_back(b, a, -1.0);
  }
  Eigen::SparseMatrix<double> lap(n, n);
  lap.setFromTriplets(base.begin(), base.end());
  const Eigen::VectorXd rhs0 = lap * t;  // the change's smoothness and anchor, around the target
  std::vector<char> active(p.order.size(), 0);
  std::vector<double> shift(p.order.size(), 0.0);  // augmented-Lagrangian offsets of the active gaps
  Eigen::VectorXd z = t;
  auto gap = [&](std::size_t i) { return z[p.order[i].first] - z[p.order[i].second]; };
  for (int round = 0; round < o.max_rounds; ++round) {
    bool changed = false;
    for (std::size_t i = 0; i < p.order.size(); ++i) {
      if (!active[i] && gap(i) < o.min_gap * (1 - 1e-3)) active[i] = 1, changed = true;
      // An active pair that the penalty pulls together (a negative multiplier) is released.
      if (active[i] && round > 0 && o.min_gap + shift[i] - gap(i) < -1e-3 * o.min_gap)
        active[i] = 0, shift[i] = 0, changed = true;
    }
    if (!changed) break;
    std::vector<Eigen::Triplet<double>> a = base;
    for (std::size_t i = 0; i < p.order.size(); ++i) {
      if (!active[i]) continue;
      const auto [f, b] = p.order[i];
      a.emplace_back(f, f, o.stiffness), a.emplace_back(b, b, o.stiffness);
      a.emplace_back(f, b, -o.stiffness), a.emplace_back(b, f, -o.stiffness);
    }
    Eigen::SparseMatrix<double> m(n, n);
    m.setFromTriplets(a.begin(), a.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(m);
    if (solver.info() != Eigen::Success) throw NumericalFailure("enforce_stack_order: the system is singular");
    // The penalty alone leaves active gaps short by force / stiffness; raising each one's target by
    // its shortfall (the same factorization) closes them.
    for (int inner = 0; inner < 30; ++inner) {
      Eigen::VectorXd rhs = rhs0;
      for (std::size_t i = 0; i < p.order.size(); ++i) {
        if (!active[i]) continue;
        const double g = o.stiffness * (o.min_gap + shift[i]);
        rhs[p.order[i].first] += g, rhs[p.order[i].second] -= g;
      }
      z = solver.solve(rhs);
      double short_by = 0;
      for (std::size_t i = 0; i < p.order.size(); ++i)
        if (active[i]) {
          shift[i] = std::max(0.0, shift[i] + o.min_gap - gap(i));
          short_by = std::max(short_by, o.min_gap - gap(i));
        }
      if (short_by < 1e-3 * o.min_gap) break;
    }
  }
  return {z.data(), z.data() + n};
}

std::size_t stack_order_violations(const Paneling& p, const std::vector<double>& z) {
  std::size_t n = 0;
  for (const auto& [front, back] : p.order)
    n += !(z[static_cast<std::size_t>(front)] > z[static_cast<std::size_t>(back)]);
  return n;
}

}  // namespace inkshape::core
