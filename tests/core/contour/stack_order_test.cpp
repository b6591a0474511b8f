#include "inkshape/core/contour/stack_order.h"

#include <gtest/gtest.h>

#include "inkshape/core/contour/embedding.h"

#include "contour_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

TEST(StackOrder, AFlatTargetIsPushedApartByTheGap) {
  const Paneled p = paneled(labeled("bean"));
  const std::vector<double> flat(p.paneling.vertex_count(), 0.0);
  EXPECT_EQ(stack_order_violations(p.paneling, flat), p.paneling.order.size());
  StackOrderOptions o;
  o.min_gap = 2.0;
  const std::vector<double> z = enforce_stack_order(p.paneling, flat, o);
  EXPECT_EQ(stack_order_violations(p.paneling, z), 0u);
  for (const auto& [front, back] : p.paneling.order) EXPECT_GT(z[front] - z[back], 0.99 * o.min_gap);
}

// Nothing moves when every stack already has the gap (the embedding is strictly ordered).
TEST(StackOrder, AnOrderedTargetIsKept) {
  const Paneled p = paneled(labeled("bean"));
  const std::vector<double> target = embed_paneling(p.drawing, p.triangulation, p.paneling);
  StackOrderOptions o;
  o.min_gap = 1e300;
  for (const auto& [front, back] : p.paneling.order)
    o.min_gap = std::min(o.min_gap, 0.5 * (target[front] - target[back]));
  ASSERT_GT(o.min_gap, 0);
  const std::vector<double> z = enforce_stack_order(p.paneling, target, o);
  for (std::size_t v = 0; v < z.size(); ++v) EXPECT_DOUBLE_EQ(z[v], target[v]);
}

}  // namespace
}  // namespace inkshape::core
