#include "inkshape/host/evdev/evdev_nodes.h"

#include <linux/input-event-codes.h>

#include <gtest/gtest.h>

#include "fake_sysfs.h"

namespace inkshape::host {
namespace {

TEST(EvdevNodes, BitmasksAreWordsOfSixtyFourBitsMostSignificantFirst) {
  EXPECT_EQ(sysfs_bitmask_bits("3"), (std::vector<unsigned>{0, 1}));
  EXPECT_EQ(sysfs_bitmask_bits("1c03 0 0 0 0 0"), (std::vector<unsigned>{320, 321, 330, 331, 332}));
  EXPECT_EQ(sysfs_bitmask_bits("8000000000000000 0"), (std::vector<unsigned>{127}));
  // A 32-bit kernel prints 32-bit words: BTN_TOOL_PEN (320) is then bit 0 of the tenth word.
  EXPECT_EQ(sysfs_bitmask_bits("1c03 0 0 0 0 0 0 0 0 0 0", 32), (std::vector<unsigned>{320, 321, 330, 331, 332}));
  EXPECT_EQ(sysfs_bitmask_bits("80000000 0", 32), (std::vector<unsigned>{63}));
  EXPECT_EQ(sysfs_bitmask_bits("1 0"), sysfs_bitmask_bits("1 0", 8 * sizeof(long)));
  EXPECT_TRUE(sysfs_bitmask_bits("").empty());
  EXPECT_TRUE(sysfs_bitmask_bits("0").empty());
}

TEST(EvdevNodes, OnlyPenTabletsAreListedInEventOrder) {
  test::FakeSysfs sys;
  sys.add("event12", "Wacom Intuos Pro M Pen", test::kPenKeys, test::kPenAbs);
  sys.add("event3", "AT Translated Set 2 keyboard", "402000000 3803078f800d001 feffffdfffefffff fffffffffffffffe", "0");
  sys.add("event13", "Wacom Intuos Pro M Finger", "2000 0 0 0 0 0", "3");  // BTN_TOOL_FINGER only
  sys.add("event4", "Touch screen", "400 0 0 0 0 0", "3", "2");            // BTN_TOUCH, direct
  sys.add("event2", "Cintiq Pen", test::kPenKeys, test::kPenAbs, "2", "056a", "00f8");
  const auto pens = enumerate_evdev_pens(sys.options());
  ASSERT_EQ(pens.size(), 2u);
  EXPECT_EQ(pens[0].path, "/dev/input/event2");
  EXPECT_TRUE(pens[0].direct);
  EXPECT_EQ(pens[0].product_id, 0x00f8);
  EXPECT_EQ(pens[1].path, "/dev/input/event12");
  EXPECT_EQ(pens[1].name, "Wacom Intuos Pro M Pen");
  EXPECT_EQ(pens[1].vendor_id, 0x056a);
  EXPECT_EQ(pens[1].product_id, 0x0374);
  EXPECT_FALSE(pens[1].direct);
  EXPECT_TRUE(pens[1].has_key(BTN_TOOL_RUBBER));
  EXPECT_TRUE(pens[1].pressure && pens[1].tilt_x && pens[1].tilt_y);
}

TEST(EvdevNodes, NoSysfsMeansNoPens) {
  EXPECT_TRUE(enumerate_evdev_pens({"/nonexistent/sys/class/input", "/dev/input"}).empty());
}

}  // namespace
}  // namespace inkshape::host
