#include "inkshape/core/implicit/variational_implicit.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {
namespace {

// Zero points on a unit sphere and plus points 0.1 outside (docs/implicit_surfaces.md §1).
std::vector<Constraint> sphere(int n, double radius = 1.0, Eigen::Vector3d centre = Eigen::Vector3d::Zero()) {
  std::vector<Constraint> c;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double y = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(1.0 - y * y);
    const Eigen::Vector3d d(std::cos(golden * i) * r, y, std::sin(golden * i) * r);
    c.push_back({centre + radius * d, 0.0});
    c.push_back({centre + (radius + 0.1) * d, 1.0});
  }
  return c;
}

TEST(VariationalImplicit, InterpolatesItsConstraints) {
  const auto f = VariationalImplicit::fit(sphere(100));
  EXPECT_LT(f.max_constraint_residual(), 1e-8);
  EXPECT_LT(f.value(Eigen::Vector3d::Zero()), 0.0);                 // inside
  EXPECT_GT(f.value(Eigen::Vector3d(2.0, 0.0, 0.0)), 0.0);          // outside
  EXPECT_NEAR(f.value(Eigen::Vector3d(0.0, 0.0, 1.0)), 0.0, 0.02);  // between samples, still on the sphere
}

TEST(VariationalImplicit, GradientMatchesFiniteDifferences) {
  const auto f = VariationalImplicit::fit(sphere(60));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    const Eigen::Vector3d g = f.gradient(x);
    const double h = 1e-6;
    for (int axis = 0; axis < 3; ++axis) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[axis] = h;
      const double fd = (f.value(x + e) - f.value(x - e)) / (2 * h);
      EXPECT_NEAR(g[axis], fd, 1e-5 * std::max(1.0, std::abs(fd)));
    }
  }
}

// seed §4.2: moving the centres moves the surface, with no refit.
TEST(VariationalImplicit, TranslationAndRotationNeedNoRefit) {
  const auto f = VariationalImplicit::fit(sphere(60, 0.7, {0.3, -0.2, 0.1}));
  const Eigen::Isometry3d t =
      Eigen::Translation3d(1.0, 2.0, -0.5) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  const auto g = f.transformed(t);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    EXPECT_NEAR(g.value(t * x), f.value(x), 1e-9 * std::max(1.0, std::abs(f.value(x))));
  }
  // The same as fitting the moved constraints from scratch.
  std::vector<Constraint> moved = f.constraints();
  for (Constraint& c : moved) c.position = t * c.position;
  const auto refit = VariationalImplicit::fit(moved);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    EXPECT_NEAR(g.value(x), refit.value(x), 1e-6 * std::max(1.0, std::abs(refit.value(x))));
  }
}

TEST(VariationalImplicit, CoplanarConstraintsAreASingularSystem) {
  std::vector<Constraint> flat;
  for (int i = 0; i < 20; ++i) {
    const double a = 2 * M_PI * i / 20;
    flat.push_back({{std::cos(a), std::sin(a), 0.0}, 0.0});
    flat.push_back({{1.1 * std::cos(a), 1.1 * std::sin(a), 0.0}, 1.0});
  }
  EXPECT_THROW(VariationalImplicit::fit(flat), NumericalFailure);
}

TEST(VariationalImplicit, CoincidentAndTooFewConstraintsFailClearly) {
  std::vector<Constraint> c = sphere(10);
  c.push_back(c[0]);  // the same point twice
  EXPECT_THROW(VariationalImplicit::fit(c), NumericalFailure);
  EXPECT_THROW(VariationalImplicit::fit({{{0, 0, 0}, 0}, {{1, 0, 0}, 1}}), NumericalFailure);
}

TEST(VariationalImplicit, ScaleDoesNotMatter) {
  // Normalized coordinates: a blob the size of a pixel and one the size of a room fit alike.
  for (const double s : {1e-3, 1.0, 1e3}) {
    const auto f = VariationalImplicit::fit(sphere(80, s));
    EXPECT_LT(f.value(Eigen::Vector3d::Zero()), 0.0) << s;
    // World-form weights lose a little to cancellation far from the origin: 1e-6 still.
    for (const Constraint& c : f.constraints()) EXPECT_NEAR(f.value(c.position), c.value, 1e-6) << s;
  }
}

}  // namespace
}  // namespace inkshape::core
