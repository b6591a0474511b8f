#include "inkshape/core/implicit/centre_selection.h"

#include <gtest/gtest.h>

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// Carr et al.'s greedy selection reproduces a blob from far fewer centres than samples, within
// the tolerance at every sample.
TEST(CentreSelection, FewerCentresWithinTolerance) {
  const Blob b = inflate_stroke(circle_stroke(512, 384, 150), View{}, {});
  std::vector<Constraint> c;
  std::vector<int> pairs;
  sample_surface_constraints(
      b.mesh, 0.05, 0.05, [](const Eigen::Vector3d&) { return true; }, c, pairs);
  ASSERT_GT(c.size(), 400u);
  const CentreSelection s = select_centres(c, pairs, {});
  EXPECT_LT(s.surface.centre_count(), c.size());
  EXPECT_LE(s.max_error, CentreSelectionOptions{}.tolerance);
  for (std::size_t i = 0; i < c.size(); i += 7) {
    Eigen::Vector3d g;
    const double f = s.surface.value_and_gradient(c[i].position, g);
    EXPECT_LE(std::abs(f - c[i].value) / g.norm(), CentreSelectionOptions{}.tolerance + 1e-9);
  }
}

TEST(CentreSelection, SamplesAreSpacedAndPaired) {
  const Blob b = inflate_stroke(circle_stroke(512, 384, 150), View{}, {});
  std::vector<Constraint> c;
  std::vector<int> pairs;
  sample_surface_constraints(
      b.mesh, 0.1, 0.05, [](const Eigen::Vector3d& p) { return p.x() > 0; }, c, pairs);
  for (std::size_t i = 0; i < c.size(); i += 2) {
    EXPECT_EQ(pairs[i], static_cast<int>(i + 1));
    EXPECT_EQ(c[i].value, 0.0);
    EXPECT_EQ(c[i + 1].value, 1.0);
    EXPECT_GT(c[i].position.x(), 0.0);
    for (std::size_t j = 0; j < i; j += 2) EXPECT_GE((c[i].position - c[j].position).norm(), 0.1 - 1e-12);
  }
}

}  // namespace
}  // namespace inkshape::core
