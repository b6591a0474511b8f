#include "inkshape/core/sketch/errors.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

TEST(Errors, EveryCompletabilityReasonHasItsOwnName) {
  using R = UncompletableDrawing::Reason;
  std::set<std::string> names;
  for (R r : {R::open_segment, R::cusp_in_outer_region, R::tee_in_outer_region, R::clockwise_outline,
              R::tee_from_surface_side, R::no_valid_pairing})
    names.insert(std::string(reason_name(r)));
  EXPECT_EQ(names.size(), 6u);
  EXPECT_EQ(reason_name(R::clockwise_outline), "clockwise_outline");
  const UncompletableDrawing e(R::open_segment, "stroke 2 ends in the open");
  EXPECT_EQ(e.reason(), R::open_segment);
  EXPECT_STREQ(e.what(), "stroke 2 ends in the open");
}

}  // namespace
}  // namespace inkshape::core
