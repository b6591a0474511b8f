#include "inkshape/core/curves/bishop_frames.h"

#include <cmath>
#include <functional>

#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {
namespace {

using Curve = std::function<Eigen::Vector3d(double)>;

std::vector<Eigen::Vector3d> sampled(const Curve& r, double t0, double t1, int n) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i <= n; ++i) p.push_back(r(t0 + (t1 - t0) * i / n));
  return p;
}

/// The angle that turns b1 of `a` into b1 of `b` about their common tangent (b1 toward b2 positive).
double turn_about_tangent(const BishopFrame& a, const BishopFrame& b) {
  return std::atan2(b.b1.dot(a.b2), b.b1.dot(a.b1));
}

double wrapped(double x) { return std::remainder(x, 2 * M_PI); }

TEST(BishopFrames, AreOrthonormalWithTheTangentAlongTheCurve) {
  const auto p = sampled([](double t) { return Eigen::Vector3d(std::cos(t), std::sin(2 * t), 0.3 * t); }, 0, 5, 200);
  const std::vector<BishopFrame> f = bishop_frames(p);
  ASSERT_EQ(f.size(), p.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_NEAR(f[i].tangent.norm(), 1, 1e-12);
    EXPECT_NEAR(f[i].b1.norm(), 1, 1e-12);
    EXPECT_NEAR(f[i].tangent.dot(f[i].b1), 0, 1e-12);
    EXPECT_LT((f[i].b2 - f[i].tangent.cross(f[i].b1)).norm(), 1e-12);
    const Eigen::Vector3d chord = (p[std::min(i + 1, p.size() - 1)] - p[i == 0 ? 0 : i - 1]).normalized();
    EXPECT_GT(f[i].tangent.dot(chord), 0.999);
  }
  // A chosen first normal is kept (made orthogonal to the first edge).
  const std::vector<BishopFrame> g = bishop_frames(p, Eigen::Vector3d::UnitZ());
  EXPECT_GT(g[0].b1.dot(Eigen::Vector3d::UnitZ()), 0.9);
}

// Figure 5.4: through an inflection the Frenet normal flips; the Bishop frame turns smoothly.
TEST(BishopFrames, StayContinuousThroughAnInflection) {
  const auto p = sampled([](double t) { return Eigen::Vector3d(t, std::sin(t), 0.1 * t); }, -2.5, 2.5, 400);
  const std::vector<BishopFrame> f = bishop_frames(p);
  double worst_bishop = 1, worst_frenet = 1;
  std::optional<Eigen::Vector3d> last_normal;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    worst_bishop = std::min(worst_bishop, f[i].b1.dot(f[i - 1].b1));
    const Eigen::Vector3d bend = (p[i + 1] - p[i]).normalized() - (p[i] - p[i - 1]).normalized();
    const Eigen::Vector3d across = bend - bend.dot(f[i].tangent) * f[i].tangent;
    if (across.norm() < 1e-9) continue;  // the inflection itself: no Frenet normal
    if (last_normal) worst_frenet = std::min(worst_frenet, across.normalized().dot(*last_normal));
    last_normal = across.normalized();
  }
  EXPECT_GT(worst_bishop, 0.999);
  EXPECT_LT(worst_frenet, -0.9);  // the Frenet normal flips at t = 0
}

// Parallel transport around a loop turns the frame by the holonomy: minus the total torsion (the
// Bishop normal turns against the Frenet frame at the torsion's rate, and the Frenet frame of a
// closed curve comes back to itself).
TEST(BishopFrames, FramesAtTheTwoEndsDifferByTheHolonomy) {
  // One turn of a helix: the tangent comes back; total torsion 2 pi b / sqrt(a^2 + b^2).
  const double a = 1, b = 0.5;
  const auto helix = sampled([&](double t) { return Eigen::Vector3d(a * std::cos(t), a * std::sin(t), b * t); }, 0,
                             2 * M_PI + 2 * M_PI / 2000, 2001);  // one edge past the turn: the same edge again
  const std::vector<BishopFrame> h = bishop_frames(helix);
  const double torsion = 2 * M_PI * b / std::sqrt(a * a + b * b);
  EXPECT_NEAR(wrapped(turn_about_tangent(h[0], h[h.size() - 2]) + torsion), 0, 2e-3);
  // A planar loop: no holonomy.
  const auto circle =
      sampled([](double t) { return Eigen::Vector3d(std::cos(t), std::sin(t), 0); }, 0, 2 * M_PI + 2 * M_PI / 500, 501);
  const std::vector<BishopFrame> c = bishop_frames(circle);
  EXPECT_NEAR(wrapped(turn_about_tangent(c[0], c[c.size() - 2])), 0, 1e-9);
  // A closed trefoil knot, its total torsion integrated from the analytic derivatives.
  auto knot = [](double t) {
    return Eigen::Vector3d((2 + std::cos(3 * t)) * std::cos(2 * t), (2 + std::cos(3 * t)) * std::sin(2 * t),
                           std::sin(3 * t));
  };
  double total = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * (i + 0.5) / n, e = 1e-3;
    const Eigen::Vector3d d1 = (knot(t + e) - knot(t - e)) / (2 * e);
    const Eigen::Vector3d d2 = (knot(t + e) - 2 * knot(t) + knot(t - e)) / (e * e);
    const Eigen::Vector3d d3 =
        (knot(t + 2 * e) - 2 * knot(t + e) + 2 * knot(t - e) - knot(t - 2 * e)) / (2 * e * e * e);
    total += d1.cross(d2).dot(d3) / d1.cross(d2).squaredNorm() * d1.norm() * (2 * M_PI / n);
  }
  const auto loop = sampled(knot, 0, 2 * M_PI + 2 * M_PI / 4000, 4001);
  const std::vector<BishopFrame> k = bishop_frames(loop);
  EXPECT_GT(std::abs(wrapped(total)), 0.1);  // a loop with holonomy to measure
  EXPECT_NEAR(wrapped(turn_about_tangent(k[0], k[k.size() - 2]) + total), 0, 5e-3);
}

TEST(BishopFrames, ACurveThatTurnsBackOrRepeatsAPointIsRefused) {
  auto message = [](const std::vector<Eigen::Vector3d>& p) {
    try {
      (void)bishop_frames(p);
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(message({{0, 0, 0}, {1, 0, 0}, {0.5, 0, 0}}), testing::HasSubstr("turns back on itself at point 2"));
  EXPECT_THAT(message({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}}), testing::HasSubstr("points 2 and 3 of the curve coincide"));
  EXPECT_THAT(message({{0, 0, 0}}), testing::HasSubstr("at least two points"));
}

}  // namespace
}  // namespace inkshape::core
