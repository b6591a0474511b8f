#include "inkshape/host/hidapi/hid_pen_source.h"

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

// This machine has no tablet: enumeration works and is empty, opening says so plainly.
TEST(HidPenSource, NoTabletIsAClearAnswer) {
  auto pens = enumerate_pen_devices();
  ASSERT_TRUE(pens) << pens.error().message;
  if (!pens->empty()) GTEST_SKIP() << "a tablet is connected";
  HidOpenOptions o;
  o.vendor_id = 0x256c;
  o.product_id = 0x006d;
  auto src = HidPenSource::open(o);
  ASSERT_FALSE(src);
  EXPECT_NE(src.error().message.find("no pen tablet"), std::string::npos);
  o = {};
  o.path = "/dev/hidraw-does-not-exist";
  auto p = HidPenSource::open(o);
  ASSERT_FALSE(p);
  EXPECT_NE(p.error().message.find("cannot open"), std::string::npos);
}

TEST(HidPenSource, SysfsDescriptorOfAMissingNode) {
  auto d = read_sysfs_report_descriptor("/dev/hidraw999");
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find("/sys/class/hidraw/hidraw999"), std::string::npos);
}

}  // namespace
}  // namespace inkshape::host
