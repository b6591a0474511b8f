#include "inkshape/core/sketch/counted.h"

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

TEST(Counted, OneTakesTheNounAndEveryOtherCountItsPlural) {
  EXPECT_EQ(counted(1, "tee"), "1 tee");
  EXPECT_EQ(counted(0, "tee"), "0 tees");
  EXPECT_EQ(counted(2, "cusp"), "2 cusps");
  EXPECT_EQ(counted(1, "vertex", "vertices"), "1 vertex");
  EXPECT_EQ(counted(3, "vertex", "vertices"), "3 vertices");
}

}  // namespace
}  // namespace inkshape::core
