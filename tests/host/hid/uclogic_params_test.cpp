#include "inkshape/host/hid/uclogic_params.h"

#include <vector>

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

TEST(UclogicParams, TheProtocolsStringIndex) {
  EXPECT_EQ(uclogic_params_index(UclogicInit::v1), 0x64);
  EXPECT_EQ(uclogic_params_index(UclogicInit::v2), 0xC8);
}

TEST(UclogicParams, MalformedDescriptors) {
  EXPECT_FALSE(parse_uclogic_params(std::vector<std::uint8_t>{0x05, 0x03, 1, 2, 3}, UclogicInit::v2));
  EXPECT_FALSE(parse_uclogic_params(std::vector<std::uint8_t>{0x04, 0x02, 1, 2}, UclogicInit::v1));
  EXPECT_FALSE(parse_uclogic_params(std::vector<std::uint8_t>{0x09, 0x03, 1, 2}, UclogicInit::v1));
  std::vector<std::uint8_t> zero(18, 0);
  zero[0] = 18;
  zero[1] = 3;
  zero[3] = 0x80;  // not text, but X and Y are zero
  EXPECT_FALSE(parse_uclogic_params(zero, UclogicInit::v2));
}

TEST(UclogicParams, ParamsGoIntoTheLayout) {
  PenLayout l;
  PenReportLayout r;
  r.x = FieldLocation{16, 16, false, 0, 1};
  r.y = FieldLocation{32, 16, false, 0, 1};
  r.pressure = FieldLocation{48, 16, false, 0, 1};
  l.reports = {r};
  UclogicParams p{UclogicInit::v2, 50800, 31750, 8191, 5080};
  apply_uclogic_params(p, l);
  EXPECT_EQ(l.reports[0].x->logical_max, 50800);
  EXPECT_EQ(l.reports[0].pressure->logical_max, 8191);
  EXPECT_NEAR(*l.reports[0].y->physical_max, 158.75, 1e-9);
}

}  // namespace
}  // namespace inkshape::host
