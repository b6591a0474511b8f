#include "inkshape/core/curves/sight_line_depths.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

// A straight profile has no second differences: fitted exactly, and continued straight through
// points without a match.
TEST(SightLineDepths, AStraightProfileIsKeptAndContinued) {
  std::vector<double> t, w;
  for (int j = 0; j < 50; ++j) t.push_back(0.1 * j - 1), w.push_back(j % 3 == 0 ? 1.0 : 0.0);
  for (int j = 0; j < 50; ++j)
    if (w[j] == 0) t[j] = 99;  // what an unmatched point holds does not matter
  const std::vector<double> fit = fit_sight_line_depths(t, w);
  for (int j = 0; j < 50; ++j) EXPECT_NEAR(fit[static_cast<std::size_t>(j)], 0.1 * j - 1, 1e-6) << j;
}

// Noise on a smooth profile is damped; where the matches say little (a glancing crossing), the
// neighbours decide.
TEST(SightLineDepths, NoiseIsDampedAndWeakMatchesFollowTheirNeighbours) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.02);
  std::vector<double> truth, t, w;
  for (int j = 0; j < 200; ++j) {
    truth.push_back(std::sin(j / 30.0));
    const bool glancing = j >= 90 && j < 110;
    t.push_back(truth.back() + (glancing ? 0.5 : noise(rng)));
    w.push_back(glancing ? 0.001 : 1.0);
  }
  SightLineDepthOptions o;
  o.window = 4;
  const std::vector<double> fit = fit_sight_line_depths(t, w, o);
  double raw = 0, fitted = 0, worst_glancing = 0;
  for (int j = 0; j < 200; ++j) {
    if (j >= 90 && j < 110) {
      worst_glancing = std::max(worst_glancing, std::abs(fit[static_cast<std::size_t>(j)] - truth[static_cast<std::size_t>(j)]));
      continue;
    }
    raw += std::pow(t[static_cast<std::size_t>(j)] - truth[static_cast<std::size_t>(j)], 2);
    fitted += std::pow(fit[static_cast<std::size_t>(j)] - truth[static_cast<std::size_t>(j)], 2);
  }
  EXPECT_LT(fitted, raw / 4);
  EXPECT_LT(worst_glancing, 0.05);
}

TEST(SightLineDepths, FewerThanTwoMatchesLeaveTheDepthsAsTheyAre) {
  const std::vector<double> t{1, 2, 3, 4}, w{0, 1, 0, 0};
  EXPECT_EQ(fit_sight_line_depths(t, w), t);
}

}  // namespace
}  // namespace inkshape::core
