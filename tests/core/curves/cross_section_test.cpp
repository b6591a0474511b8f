#include "inkshape/core/curves/cross_section.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

#include "hand_drawn.h"

namespace inkshape::core {
namespace {

std::vector<Eigen::Vector2d> ellipse(double a, double b, int n, Eigen::Vector2d centre = Eigen::Vector2d::Zero()) {
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    p.push_back(centre + Eigen::Vector2d(a * std::cos(t), b * std::sin(t)));
  }
  return p;
}

double theta(int k, int n) { return 2 * M_PI * k / n; }

// seed §5.1.3: r(theta) of an ellipse, drawn either way round.
TEST(CrossSection, TheRadiusFunctionOfAnEllipse) {
  const double a = 0.6, b = 0.3;
  std::vector<Eigen::Vector2d> outline = ellipse(a, b, 400);
  for (int pass = 0; pass < 2; ++pass) {
    const CrossSection s = star_section(outline, 64);
    ASSERT_EQ(s.radius.size(), 64u);
    for (int k = 0; k < 64; ++k) {
      const double c = std::cos(theta(k, 64)), d = std::sin(theta(k, 64));
      EXPECT_NEAR(s.radius[static_cast<std::size_t>(k)], a * b / std::hypot(b * c, a * d), 2e-4) << k;
    }
    std::reverse(outline.begin(), outline.end());  // clockwise now
  }
}

// A triangle around the curve but not centred on it: each sampled point lies on its boundary.
TEST(CrossSection, AnOffCentreTriangleIsSampledOnItsEdges) {
  const std::vector<Eigen::Vector2d> tri = {{-0.3, -0.2}, {0.5, -0.1}, {0.0, 0.6}};
  const CrossSection s = star_section(tri, 48);
  for (int k = 0; k < 48; ++k) {
    const Eigen::Vector2d p =
        s.radius[static_cast<std::size_t>(k)] * Eigen::Vector2d(std::cos(theta(k, 48)), std::sin(theta(k, 48)));
    double nearest = 1e9;
    for (std::size_t e = 0; e < 3; ++e) {
      const Eigen::Vector2d u = tri[e], v = tri[(e + 1) % 3];
      const double f = std::clamp((p - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
      nearest = std::min(nearest, (u + f * (v - u) - p).norm());
    }
    EXPECT_LT(nearest, 1e-9) << k;
  }
}

TEST(CrossSection, OutlinesThatAreNotStarShapedAroundTheCurveAreRefused) {
  auto message = [](const std::vector<Eigen::Vector2d>& o) {
    try {
      (void)star_section(o);
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // Around the curve once, but folding back between 270 and 225 degrees: the ray at 240 degrees
  // meets it three times.
  EXPECT_THAT(message({{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {-0.5, -0.5}, {1, -0.2}}),
              testing::HasSubstr("not star-shaped"));
  EXPECT_THAT(message(ellipse(0.2, 0.2, 40, {1, 1})), testing::HasSubstr("goes around the curve 0 times"));
  EXPECT_THAT(message({{0, 0}, {1, 0}, {0, 1}}), testing::HasSubstr("passes through the curve"));
  EXPECT_THAT(message({{1, 0}, {0, 1}}), testing::HasSubstr("at least 3 points"));
}

// A section as a hand draws it (tests/core/hand_drawn.h: wobble, jitter, uneven spacing), around an
// ellipse 60 x 40 px: stopping 15 degrees short of its start, or running 25 degrees on past it.
// Either way one section, within the hand's wobble of the ellipse.
TEST(CrossSection, AHandDrawnSectionThatDoesNotCloseExactlyStillMakesOne) {
  const double a = 60, b = 40;
  for (const double end_degrees : {345.0, 385.0}) {
    for (std::uint32_t seed = 1; seed <= 5; ++seed) {
      SCOPED_TRACE(std::to_string(end_degrees) + " degrees, seed " + std::to_string(seed));
      std::vector<Eigen::Vector2d> exact;
      for (double t = 0; t <= end_degrees; t += 1)
        exact.push_back({a * std::cos(t * M_PI / 180), b * std::sin(t * M_PI / 180)});
      std::vector<Eigen::Vector2d> hand = test_hand::hand_drawn_line(exact, seed);
      const CrossSection s = star_section(hand, 64);
      double worst = 0;
      for (int k = 0; k < 64; ++k) {
        const double c = std::cos(theta(k, 64)), d = std::sin(theta(k, 64));
        const double truth = a * b / std::hypot(b * c, a * d);
        // The chord closing a 15 degree gap cuts inside the ellipse there; elsewhere the wobble.
        if (end_degrees < 360 && theta(k, 64) > 340 * M_PI / 180) continue;
        worst = std::max(worst, std::abs(s.radius[static_cast<std::size_t>(k)] - truth) / truth);
      }
      EXPECT_LT(worst, 0.08);
    }
  }
}

TEST(CrossSection, SectionsAlongACurvePropagateOrInterpolate) {
  const CrossSection small = circle_section(0.2, 16), big = circle_section(0.6, 16);
  // One key: the same section everywhere, or tapered.
  const auto same = sections_along({{0.3, small}}, {0, 0.5, 1});
  for (const CrossSection& s : same) EXPECT_EQ(s, small);
  const auto taper = sections_along({{0.3, big}}, {0, 0.5, 1}, {1, 0.5});
  EXPECT_DOUBLE_EQ(taper[1].radius[0], 0.6 * 0.75);
  EXPECT_DOUBLE_EQ(taper[2].radius[0], 0.3);
  // Two keys: held beyond them, interpolated between.
  const auto two = sections_along({{0.8, big}, {0.2, small}}, {0, 0.2, 0.5, 0.8, 1});
  EXPECT_DOUBLE_EQ(two[0].radius[3], 0.2);
  EXPECT_DOUBLE_EQ(two[2].radius[3], 0.4);
  EXPECT_DOUBLE_EQ(two[4].radius[3], 0.6);
  EXPECT_DOUBLE_EQ(interpolate_sections(small, big, 0.25).radius[5], 0.3);
  EXPECT_THROW((void)sections_along({}, {0}), InvalidInput);
  EXPECT_THROW((void)interpolate_sections(small, circle_section(1, 8), 0.5), InvalidInput);
}

}  // namespace
}  // namespace inkshape::core
