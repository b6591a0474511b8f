// growing_fit.h is private to core/implicit; this file alone sees it (tests/CMakeLists.txt).
#include "growing_fit.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {
namespace {

// Zero and plus points of a bumpy ellipsoid centred at `at`, in random order.
std::vector<Constraint> bumpy_ellipsoid(int n, const Eigen::Vector3d& at, double size, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Constraint> c;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d p = size * Eigen::Vector3d(2 * d.x(), d.y() + 0.3 * std::sin(5 * d.x()), 0.7 * d.z());
    c.push_back({at + p, 0.0});
    c.push_back({at + 1.04 * p, 1.0});
  }
  return c;
}

// The oracle: the interpolant of all the constraints at once, as VariationalImplicit::fit
// solves it (another reduction of the same system), compared at points around the surface.
void expect_same_function(const VariationalImplicit& a, const VariationalImplicit& b, const Eigen::Vector3d& at,
                          double size) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  double worst = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d x = at + size * Eigen::Vector3d(u(rng), u(rng), u(rng));
    worst = std::max(worst, std::abs(a.value(x) - b.value(x)));
  }
  EXPECT_LT(worst, 1e-7);
}

TEST(GrowingFit, AddedInRoundsItIsTheInterpolantOfTheWhole) {
  for (const auto& [at, size] : {std::pair{Eigen::Vector3d(0, 0, 0), 1.0}, std::pair{Eigen::Vector3d(900, -400, 50), 0.02}}) {
    const std::vector<Constraint> all = bumpy_ellipsoid(300, at, size, 4);
    GrowingFit fit(all, 200);  // less room than it takes: it grows
    for (std::size_t start = 0; start < all.size(); start += 150)
      fit.add(std::vector<Constraint>(all.begin() + static_cast<std::ptrdiff_t>(start),
                                      all.begin() + static_cast<std::ptrdiff_t>(std::min(all.size(), start + 150))));
    ASSERT_EQ(fit.size(), all.size());
    const VariationalImplicit grown = fit.surface();
    EXPECT_EQ(grown.centre_count(), all.size());
    EXPECT_LT(grown.max_constraint_residual(), 1e-8);
    expect_same_function(grown, VariationalImplicit::fit(all), at, size);
  }
}

TEST(GrowingFit, RefusesWhatTheFitRefusesAndKeepsWhatItHad) {
  const std::vector<Constraint> all = bumpy_ellipsoid(40, Eigen::Vector3d::Zero(), 1.0, 7);
  EXPECT_THROW(GrowingFit(all, 80).add({all.begin(), all.begin() + 4}), NumericalFailure);  // fewer than 5
  std::vector<Constraint> flat;
  for (int i = 0; i < 20; ++i) flat.push_back({Eigen::Vector3d(std::cos(i), std::sin(i), 0.0), i % 2 ? 1.0 : 0.0});
  EXPECT_THROW(GrowingFit(flat, 20).add(flat), NumericalFailure);  // all in one plane
  GrowingFit fit(all, 80);
  fit.add({all.begin(), all.begin() + 60});
  const VariationalImplicit before = fit.surface();
  EXPECT_THROW(fit.add({all[10]}), NumericalFailure);  // a constraint it has already: coincident
  EXPECT_EQ(fit.size(), 60u);
  fit.add({all.begin() + 60, all.end()});
  expect_same_function(fit.surface(), VariationalImplicit::fit(all), Eigen::Vector3d::Zero(), 1.0);
  EXPECT_EQ(before.centre_count(), 60u);
}

}  // namespace
}  // namespace inkshape::core
