#include "inkshape/core/curves/sight_line_depths.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

// docs/curves.md §3c.
std::vector<double> fit_sight_line_depths(const std::vector<double>& measured, const std::vector<double>& weight,
                                          const SightLineDepthOptions& o) {
  const int n = static_cast<int>(measured.size());
  int weighted = 0;
  for (double w : weight) weighted += w > 0;
  if (n < 3 || weighted < 2) return measured;
  const double lambda = o.window * o.window * o.window * o.window;
  std::vector<Eigen::Triplet<double>> a;
  Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j) {
    a.emplace_back(j, j, weight[static_cast<std::size_t>(j)]);
    r[j] = weight[static_cast<std::size_t>(j)] * measured[static_cast<std::size_t>(j)];
  }
  // The second differences (1, -2, 1) at every interior point, squared.
  for (int j = 1; j + 1 < n; ++j) {
    const int idx[3] = {j - 1, j, j + 1};
    const double c[3] = {1, -2, 1};
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) a.emplace_back(idx[p], idx[q], lambda * c[p] * c[q]);
  }
  Eigen::SparseMatrix<double> m(n, n);
  m.setFromTriplets(a.begin(), a.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(m);
  const Eigen::VectorXd t = solver.info() == Eigen::Success ? Eigen::VectorXd(solver.solve(r)) : Eigen::VectorXd();
  if (solver.info() != Eigen::Success || !t.allFinite())
    throw NumericalFailure("fit_sight_line_depths: the depths cannot be fitted to the matches");
  return {t.data(), t.data() + n};
}

}  // namespace inkshape::core
