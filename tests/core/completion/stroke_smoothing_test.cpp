#include "inkshape/core/completion/stroke_smoothing.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

// A circle of radius r sampled unevenly (`spacing` px apart at most) with Gaussian jitter (a hand's
// pen, docs/contour_labels.md §3.2).
std::vector<StrokePoint> jittered_circle(double r, double sigma, unsigned seed, double spacing = 7.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> jitter(0, sigma);
  std::uniform_real_distribution<double> step(spacing / 4, spacing);
  std::vector<StrokePoint> p;
  for (double s = 0; s < 2 * M_PI * r; s += step(rng))
    p.push_back({500 + r * std::cos(s / r) + jitter(rng), 400 + r * std::sin(s / r) + jitter(rng)});
  return p;
}

double radial_rms(const std::vector<StrokePoint>& p, double r) {
  double sum = 0;
  for (const auto& q : p) sum += std::pow(std::hypot(q.x - 500, q.y - 400) - r, 2);
  return std::sqrt(sum / static_cast<double>(p.size()));
}

TEST(StrokeSmoothing, ResamplesEvenlyAndKeepsOpenEnds) {
  const std::vector<StrokePoint> p{{0, 0, 0.0}, {1, 0, 0.1}, {9, 0, 0.9}, {10, 0, 1.0}, {17, 0, 0.3}};
  const auto q = resample_evenly(p, false, 2.0);
  EXPECT_EQ(q.front(), p.front());
  EXPECT_EQ(q.back(), p.back());
  ASSERT_EQ(q.size(), 10u);  // 17 px in 9 steps of 1.89
  for (std::size_t i = 1; i < q.size(); ++i) EXPECT_NEAR(q[i].x - q[i - 1].x, 17.0 / 9.0, 1e-9);
  EXPECT_NEAR(q[5].pressure, 0.9 + 0.1 * (q[5].x - 9), 1e-9);  // interpolated with the position
}

TEST(StrokeSmoothing, ResamplesAClosedStrokeAroundItsClosingSegment) {
  const std::vector<StrokePoint> square{{0, 0}, {20, 0}, {20, 20}, {0, 20}};
  const auto q = resample_evenly(square, true, 2.0);
  EXPECT_EQ(q.size(), 40u);  // 80 px of perimeter, the first point not repeated
  EXPECT_NEAR(std::hypot(q.back().x - q.front().x, q.back().y - q.front().y), 2.0, 1e-9);
}

// Jitter goes (the radial error halves where a tablet samples densely, 0.5 to 2 px apart), the shape
// stays (a 100 px circle shrinks by sigma^2 / 2R = 0.05 px).
TEST(StrokeSmoothing, RemovesJitterWithoutShrinkingTheShape) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const auto raw = jittered_circle(100, 0.35, seed, 2.0);
    const auto smooth = smooth_stroke(raw, true);
    EXPECT_LT(radial_rms(smooth, 100), radial_rms(raw, 100) / 2);
    double mean = 0;
    for (const auto& q : smooth) mean += std::hypot(q.x - 500, q.y - 400) / static_cast<double>(smooth.size());
    EXPECT_NEAR(mean, 100, 0.15);
  }
}

// A drawn corner persists over more than the jitter's reach: it is found, and it stays where it was
// drawn, sharp; jitter on a straight line makes none.
TEST(StrokeSmoothing, KeepsDrawnCornersSharp) {
  std::mt19937 rng(7);
  std::normal_distribution<double> jitter(0, 0.35);
  std::vector<StrokePoint> v;  // a V: down 60 px, a corner at (300, 260), up again
  for (double s = 0; s <= 120; s += 2.5) {
    const double x = 240 + s, y = 200 + (s <= 60 ? s : 120 - s);
    v.push_back({x + jitter(rng), y + jitter(rng)});
  }
  const auto smooth = smooth_stroke(v, false);
  const auto corners = drawn_corners(resample_evenly(v, false, 2.0), false);
  ASSERT_EQ(corners.size(), 1u);
  double nearest = 1e9;
  for (const auto& q : smooth) nearest = std::min(nearest, std::hypot(q.x - 300, q.y - 260));
  EXPECT_LT(nearest, 1.0);  // a rounded corner would keep a gap of several pixels
  std::vector<StrokePoint> straight;
  for (double s = 0; s <= 200; s += 3) straight.push_back({100 + s + jitter(rng), 300 + jitter(rng)});
  EXPECT_TRUE(drawn_corners(resample_evenly(straight, false, 2.0), false).empty());
}

TEST(StrokeSmoothing, PinsTheEndsOfAnOpenStroke) {
  const auto raw = jittered_circle(80, 0.35, 3);
  const std::vector<StrokePoint> arc(raw.begin(), raw.begin() + static_cast<std::ptrdiff_t>(raw.size() / 3));
  const auto smooth = smooth_stroke(arc, false);
  EXPECT_EQ(position(smooth.front()), position(arc.front()));
  EXPECT_EQ(position(smooth.back()), position(arc.back()));
}

}  // namespace
}  // namespace inkshape::core
