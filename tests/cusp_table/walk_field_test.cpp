#include "inkshape/cusp_table/walk_field.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace inkshape::cusp_table {
namespace {

constexpr WalkFieldGrid kSmallGrid{.x_min = -20, .x_max = 60, .y_max = 30, .theta_bins = 16, .side_steps = 6};

WalkField simulated(std::uint64_t walks, std::uint64_t seed) {
  WalkField f(core::RandomWalkModel{}, kSmallGrid);
  f.simulate(walks, seed, 2);
  f.prepare();
  return f;
}

// The density at a cell's centre (no interpolation), without the floor that keeps logs finite.
double density(const WalkField& f, int x, int y, int t, WalkSet set) {
  return std::exp(f.log_density(x, y, 2 * std::numbers::pi * t / kSmallGrid.theta_bins, set)) - 1e-6;
}

// Mirroring is a symmetry of the model, and every walk counts once in the sided set, as itself or
// as its mirror image: so all = sided + mirrored sided, cell by cell (an exact identity of the
// counts that smoothing, being linear and symmetric, keeps).
TEST(WalkField, AllWalksAreTheSidedOnesAndTheirMirrorImages) {
  const WalkField f = simulated(20000, 1);
  const int nt = kSmallGrid.theta_bins;
  int checked = 0;
  for (int x = 2; x < 40; x += 3)
    for (int y = -12; y <= 12; y += 3)
      for (int t = 0; t < nt; t += 3) {
        const double all = density(f, x, y, t, WalkSet::all);
        if (all < 1.0) continue;
        const double mirrored = density(f, x, -y, (nt - t) % nt, WalkSet::all);
        const double sided =
            density(f, x, y, t, WalkSet::positive_side) + density(f, x, -y, (nt - t) % nt, WalkSet::positive_side);
        EXPECT_NEAR(all, mirrored, 1e-3 * all);
        EXPECT_NEAR(all, sided, 1e-3 * all) << x << " " << y << " " << t;
        ++checked;
      }
  EXPECT_GT(checked, 50);
}

// The sided walks leave toward +y: just past side_steps they are much likelier on +y than on -y
// (further out they wander back across).
TEST(WalkField, SidedWalksLeaveTowardPositiveY) {
  const WalkField f = simulated(20000, 2);
  for (int x = 7; x <= 12; x += 1) {
    const double plus = density(f, x, 2, 0, WalkSet::positive_side) + density(f, x, 2, 1, WalkSet::positive_side);
    const double minus = density(f, x, -2, 0, WalkSet::positive_side) +
                         density(f, x, -2, kSmallGrid.theta_bins - 1, WalkSet::positive_side);
    EXPECT_GT(plus, 3 * minus) << "x = " << x;
  }
}

// Batches are reproducible from their seed (a resumed run makes the same table), and a checkpoint
// restores exactly what was saved, only into a field of the same model and grid.
TEST(WalkField, SerializeRestoresAndSeedsReproduce) {
  WalkField a(core::RandomWalkModel{}, kSmallGrid), b(core::RandomWalkModel{}, kSmallGrid);
  a.simulate(3000, 7, 2);
  b.simulate(3000, 7, 2);
  EXPECT_EQ(a.serialize(), b.serialize());
  WalkField c(core::RandomWalkModel{}, kSmallGrid);
  ASSERT_TRUE(c.restore(a.serialize()));
  EXPECT_EQ(c.walks(), 3000u);
  EXPECT_EQ(c.serialize(), a.serialize());
  WalkFieldGrid other = kSmallGrid;
  other.side_steps = 9;
  WalkField d(core::RandomWalkModel{}, other);
  EXPECT_FALSE(d.restore(a.serialize()));
  EXPECT_FALSE(d.restore("not a checkpoint"));
  EXPECT_EQ(d.walks(), 0u);
}

TEST(WalkField, LookupsNeedPrepare) {
  WalkField f(core::RandomWalkModel{}, kSmallGrid);
  f.simulate(100, 1, 1);
  EXPECT_THROW(f.log_density(1, 0, 0), std::logic_error);
  f.prepare();
  EXPECT_TRUE(std::isfinite(f.log_density(1, 0, 0)));
  EXPECT_EQ(f.log_density(500, 0, 0), -std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace inkshape::cusp_table
