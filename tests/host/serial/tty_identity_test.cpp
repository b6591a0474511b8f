#include "inkshape/host/serial/tty_identity.h"

#include <fstream>

#include <gtest/gtest.h>

#include "fake_tty_tree.h"

namespace inkshape::host {
namespace {

void touch(const std::string& path) { std::ofstream(path) << ""; }

TEST(TtyIdentity, AUsbTtyIsKnownByItsByIdLinkSerialNumberAndIds) {
  test::FakeTtyTree tree("identity");
  tree.plug("ttyACM0", "1-2", "E6614103E7");
  touch(tree.node("ttyACM0"));
  const auto id = tty_identity(tree.node("ttyACM0"), tree.roots());
  ASSERT_TRUE(id);
  EXPECT_EQ(id->by_id, tree.by_id("E6614103E7"));
  EXPECT_EQ(id->usb_serial, "E6614103E7");
  EXPECT_EQ(id->vendor_id, 0x1209);
  EXPECT_EQ(id->product_id, 0x1e55);
  EXPECT_EQ(tty_identity(tree.by_id("E6614103E7"), tree.roots()), id);  // named by its link too
}

TEST(TtyIdentity, APtyOrAMissingNodeHasNone) {
  test::FakeTtyTree tree("none");
  touch(tree.node("pts5"));
  EXPECT_FALSE(tty_identity(tree.node("pts5"), tree.roots()));
  EXPECT_FALSE(tty_identity(tree.node("ttyACM7"), tree.roots()));
}

TEST(TtyIdentity, AReplugOnAnotherTtyIsFoundByTheLinkThenByTheSerialNumber) {
  test::FakeTtyTree tree("find");
  tree.plug("ttyACM0", "1-2", "AAA");
  touch(tree.node("ttyACM0"));
  const auto id = *tty_identity(tree.node("ttyACM0"), tree.roots());
  tree.unplug("ttyACM0", "AAA");
  EXPECT_FALSE(find_tty(id, tree.roots()));  // unplugged
  tree.plug("ttyACM0", "1-3", "BBB");        // another tablet took the old number
  tree.plug("ttyACM1", "1-2", "AAA");        // ours came back as ttyACM1
  touch(tree.node("ttyACM1"));
  EXPECT_EQ(find_tty(id, tree.roots()), tree.by_id("AAA"));
  std::filesystem::remove(tree.by_id("AAA"));  // no udev by-id rule: the serial number finds it
  EXPECT_EQ(find_tty(id, tree.roots()), tree.node("ttyACM1"));
}

TEST(TtyIdentity, OneTabletIsTheSameSerialNumberAndIds) {
  const TtyIdentity a{"", "AAA", 0x1209, 0x1e55};
  EXPECT_TRUE(a.same_device(TtyIdentity{"/dev/serial/by-id/x", "AAA", 0x1209, 0x1e55}));
  EXPECT_FALSE(a.same_device(TtyIdentity{"", "BBB", 0x1209, 0x1e55}));
  EXPECT_FALSE(a.same_device(TtyIdentity{"", "AAA", 0x1209, 0x0001}));
  const TtyIdentity none{"", "", 0x1209, 0x1e55};
  EXPECT_FALSE(none.same_device(none));  // without a serial number nothing names it
}

TEST(TtyIdentity, ADeviceWithoutASerialNumberIsFoundByItsLinkOnly) {
  test::FakeTtyTree tree("noserial");
  tree.plug("ttyUSB0", "1-4", "");
  touch(tree.node("ttyUSB0"));
  auto id = *tty_identity(tree.node("ttyUSB0"), tree.roots());
  EXPECT_TRUE(id.usb_serial.empty());
  id.by_id.clear();
  EXPECT_FALSE(find_tty(id, tree.roots()));  // nothing names it but its old path
}

}  // namespace
}  // namespace inkshape::host
