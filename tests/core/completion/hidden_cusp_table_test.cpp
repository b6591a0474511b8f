#include "inkshape/core/completion/hidden_cusp_table.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {
namespace {

using V = Eigen::Vector2d;

TEST(HiddenCuspTable, BundledTableLoadsWithItsModel) {
  const HiddenCuspTable t = HiddenCuspTable::bundled();
  EXPECT_EQ(t.alpha_bins(), 72);
  EXPECT_EQ(t.phi_bins(), 72);
  EXPECT_GE(t.scales_steps().size(), 3u);
  EXPECT_GE(t.walks(), 1'000'000u);
  EXPECT_EQ(t.entries().size(), t.scales_steps().size() * 72u * 72u);
  for (const auto& e : t.entries()) ASSERT_TRUE(std::isfinite(e.x) && std::isfinite(e.y) && std::isfinite(e.theta));
}

TEST(HiddenCuspTable, TextRoundTripAndErrors) {
  const HiddenCuspTable t(RandomWalkModel{}, 2, 3, {10, 20},
                          std::vector<HiddenCuspEntry>(12, {0.5f, -0.25f, 1.0f, -3.0f}), 42);
  const HiddenCuspTable u = HiddenCuspTable::parse(t.to_text());
  EXPECT_EQ(u.alpha_bins(), 2);
  EXPECT_EQ(u.phi_bins(), 3);
  EXPECT_EQ(u.scales_steps(), (std::vector<double>{10, 20}));
  EXPECT_EQ(u.walks(), 42u);
  EXPECT_FLOAT_EQ(u.entries()[5].y, -0.25f);
  EXPECT_THROW(HiddenCuspTable::parse("1, 2, 3"), InvalidInput);
  EXPECT_THROW(HiddenCuspTable::parse("1, 1, 1, 1, 3, 0.15, 60, 1, 10, 0, 0, 0, 0"),
               InvalidInput);  // an older format (no sides)
  EXPECT_THROW(HiddenCuspTable::parse("2, 1, 1, 1, 3, 0.15, 60, 1, 10, 0, 0, x, 0"), InvalidInput);
  EXPECT_THROW(HiddenCuspTable(RandomWalkModel{}, 2, 3, {10}, std::vector<HiddenCuspEntry>(5), 1), InvalidInput);
}

// At a grid node the lookup returns the node; between nodes it interpolates.
TEST(HiddenCuspTable, InterpolatesBetweenNodes) {
  std::vector<HiddenCuspEntry> e(4 * 4);
  for (int a = 0; a < 4; ++a)
    for (int p = 0; p < 4; ++p)
      e[static_cast<std::size_t>(a * 4 + p)] = {static_cast<float>(a), static_cast<float>(p), 0.0f, 0.0f};
  const HiddenCuspTable t(RandomWalkModel{}, 4, 4, {10}, e, 1);
  const HiddenCuspEntry n = t.normalized(2 * (2 * M_PI / 4), 1 * (2 * M_PI / 4), 10);
  EXPECT_NEAR(n.x, 2.0, 1e-6);
  EXPECT_NEAR(n.y, 1.0, 1e-6);
  const HiddenCuspEntry m = t.normalized(1.5 * (2 * M_PI / 4), 0.5 * (2 * M_PI / 4), 10);
  EXPECT_NEAR(m.x, 1.5, 1e-6);
  EXPECT_NEAR(m.y, 0.5, 1e-6);
}

// The lookup moves with the pair: rotating, translating and scaling the tee and the cusp moves the
// hidden cusp the same way (seed §3.4.3) when the scale stays within one table (the scale matters
// across tables, which is the point of having several).
TEST(HiddenCuspTable, LocateIsEquivariantUnderRigidMotion) {
  const HiddenCuspTable t = HiddenCuspTable::bundled();
  const V tee(400, 300), td(1, 0), cusp(420, 450), cd(-0.2, -1);
  const HiddenCusp h = t.locate(tee, td, cusp, cd, BranchSide::right);
  const Eigen::Rotation2Dd r(0.7);
  const V shift(-55, 130);
  const HiddenCusp g = t.locate(r * tee + shift, r * td, r * cusp + shift, r * cd, BranchSide::right);
  EXPECT_LT((g.position - (r * h.position + shift)).norm(), 1e-3);
  EXPECT_LT((g.direction - r * h.direction).norm(), 1e-6);
}

// A hidden branch on the left is the mirror image of one on the right: mirroring the pair (here in
// the canvas's x) mirrors the hidden cusp.
TEST(HiddenCuspTable, LeftBranchIsTheMirrorOfARightOne) {
  const HiddenCuspTable t = HiddenCuspTable::bundled();
  const auto mirror = [](const V& p) { return V(-p.x(), p.y()); };
  const V tee(400, 300), td(0.6, -0.8), cusp(455, 390), cd(-0.2, -1);
  const HiddenCusp right = t.locate(tee, td, cusp, cd, BranchSide::right);
  const HiddenCusp left = t.locate(mirror(tee), mirror(td), mirror(cusp), mirror(cd), BranchSide::left);
  EXPECT_LT((left.position - mirror(right.position)).norm(), 1e-3);
  EXPECT_LT((left.direction - mirror(right.direction)).norm(), 1e-6);
  // ... and differs from a right branch of the same pair: the table knows the side.
  const HiddenCusp other = t.locate(tee, td, cusp, cd, BranchSide::left);
  EXPECT_GT((other.position - right.position).norm(), 1.0);
}

// Figure 3.19's remedy: the same pair shape at two sizes gets hidden cusps that are not simply scaled
// copies (the tables at different scales differ), while one table alone would scale them exactly.
TEST(HiddenCuspTable, ScalesDiffer) {
  const HiddenCuspTable t = HiddenCuspTable::bundled();
  const V tee(0, 0), td(1, 0), cd(-0.3, -1);
  const V small_cusp(20, 40), big_cusp(100, 200);
  const HiddenCusp s = t.locate(tee, td, small_cusp, cd, BranchSide::left),
                   b = t.locate(tee, td, big_cusp, cd, BranchSide::left);
  const V scaled = s.position * 5.0;
  EXPECT_GT((b.position - scaled).norm(), 1.0) << "the table ignores scale";
}

}  // namespace
}  // namespace inkshape::core
