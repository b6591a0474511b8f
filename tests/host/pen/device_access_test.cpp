#include "inkshape/host/pen/device_access.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "inkshape/device_proto/report_descriptor.h"

#include "as_nobody.h"

namespace inkshape::host {
namespace {

/// device_access() of `node` as the unprivileged user nobody: "ok" or the problem and the fix,
/// one per line.
std::string access_as_nobody(const std::string& node) {
  return test::as_nobody([&] {
    const DeviceAccess a = device_access(node);
    return a.ok ? std::string("ok") : a.problem + "\n" + a.fix;
  });
}

class DeviceAccessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "needs root to give up privileges in a child";
    dir_ = std::filesystem::temp_directory_path() / ("inkshape_access_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    std::filesystem::permissions(dir_, std::filesystem::perms::all);  // nobody may look inside
    node_ = (dir_ / "hidraw7").string();
    std::ofstream(node_) << "x";
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }
  std::filesystem::path dir_;
  std::string node_;
};

// The case: a tablet node that exists but is root's only (mode 0600, as hidraw is on a
// stock system) gets a message naming the node, the missing permission and the fix.
TEST_F(DeviceAccessTest, AnUnreadableNodeNamesThePermissionAndTheFix) {
  ::chmod(node_.c_str(), 0600);
  const std::string got = access_as_nobody(node_);
  EXPECT_NE(got.find("cannot open " + node_), std::string::npos) << got;
  EXPECT_NE(got.find("lacks read and write permission"), std::string::npos) << got;
  EXPECT_NE(got.find("owner root, group root, mode 0600"), std::string::npos) << got;
  EXPECT_NE(got.find("70-inkshape-tablets.rules /etc/udev/rules.d/"), std::string::npos) << got;
  EXPECT_NE(got.find("udevadm trigger"), std::string::npos) << got;
  EXPECT_NE(got.find("setfacl -m u:"), std::string::npos) << got;
}

TEST_F(DeviceAccessTest, ReadOnlyIsNamedToo) {
  ::chmod(node_.c_str(), 0644);
  EXPECT_NE(access_as_nobody(node_).find("lacks write permission"), std::string::npos);
}

TEST_F(DeviceAccessTest, AnOpenNodeIsOk) {
  ::chmod(node_.c_str(), 0666);  // what the udev rule's uaccess ACL amounts to
  EXPECT_EQ(access_as_nobody(node_), "ok");
}

TEST(DeviceAccess, AMissingNodeSaysUnplugged) {
  const DeviceAccess a = device_access("/dev/hidraw-inkshape-none");
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.problem.find("does not exist"), std::string::npos);
  EXPECT_NE(a.fix.find("inkshape-replay devices"), std::string::npos);
}

// The rule the fix names exists, opens tablets with uaccess, and covers every vendor that the
// quirks files name (so a new quirk cannot leave its tablet root-only).
TEST(DeviceAccess, TheUdevRuleCoversEveryQuirkVendor) {
  std::ifstream rules(udev_rules_path());
  ASSERT_TRUE(rules) << udev_rules_path();
  const std::string text((std::istreambuf_iterator<char>(rules)), {});
  EXPECT_NE(text.find("ENV{ID_INPUT_TABLET}==\"1\", TAG+=\"uaccess\""), std::string::npos);
  for (const auto& e : std::filesystem::directory_iterator(INKSHAPE_QUIRKS_DIR)) {
    std::ifstream q(e.path());
    for (std::string line; std::getline(q, line);) {
      if (line.rfind("MatchVidPid=", 0) != 0) continue;
      const std::string vendor = line.substr(12, 4);
      EXPECT_NE(text.find("SUBSYSTEM==\"hidraw\", ATTRS{idVendor}==\"" + vendor + "\", TAG+=\"uaccess\""),
                std::string::npos)
          << e.path().filename() << ": vendor " << vendor << " has no udev rule";
    }
  }
}

// The reference tablet's serial tty (its firmware's VID:PID) is the user's, has a name that
// survives a replug, and ModemManager keeps away from it.
TEST(DeviceAccess, TheReferenceTabletsTtyIsTheUsersAndModemManagerKeepsAway) {
  std::ifstream rules(udev_rules_path());
  const std::string text((std::istreambuf_iterator<char>(rules)), {});
  char ids[96];
  std::snprintf(ids, sizeof ids, "SUBSYSTEM==\"tty\", ATTRS{idVendor}==\"%04x\", ATTRS{idProduct}==\"%04x\"",
                device_proto::kVendorId, device_proto::kProductId);
  const std::size_t at = text.find(ids);
  ASSERT_NE(at, std::string::npos) << ids;
  const std::string rule = text.substr(at, text.find('\n', at) - at);
  EXPECT_NE(rule.find("TAG+=\"uaccess\""), std::string::npos);
  EXPECT_NE(rule.find("ENV{ID_MM_DEVICE_IGNORE}=\"1\""), std::string::npos);
  EXPECT_NE(rule.find("SYMLINK+=\"inkshape-tablet\""), std::string::npos);
  EXPECT_LT(std::string("70-inkshape-tablets.rules"), std::string("77-mm-usb-device-blacklist.rules"));  // runs first
}

}  // namespace
}  // namespace inkshape::host
