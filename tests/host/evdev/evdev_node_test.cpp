#include "inkshape/host/evdev/evdev_node.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "as_nobody.h"

namespace inkshape::host {
namespace {

// The machine has no evdev nodes (no /dev/input, no uinput): what can be checked is how
// open_evdev_node refuses what is not a tablet it may read. Reading real nodes is libevdev's;
// the source's handling of what it reads is tested with nodes made of data
// (evdev_pen_source_test.cpp).

class EvdevNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("inkshape_evdev_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    std::filesystem::permissions(dir_, std::filesystem::perms::all);
    node_ = (dir_ / "event7").string();
    std::ofstream(node_) << "not an input device";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
  std::string node_;
};

TEST_F(EvdevNodeTest, AMissingNodeSaysTheTabletIsUnpluggedOrThePathWrong) {
  auto n = open_evdev_node((dir_ / "event99").string());
  ASSERT_FALSE(n);
  EXPECT_NE(n.error().message.find("does not exist"), std::string::npos) << n.error().message;
  EXPECT_NE(n.error().message.find("inkshape-replay devices"), std::string::npos);
}

TEST_F(EvdevNodeTest, AFileThatIsNotAnEvdevNodeIsSaidToBeSo) {
  auto n = open_evdev_node(node_);
  ASSERT_FALSE(n);
  EXPECT_NE(n.error().message.find("is not an evdev node"), std::string::npos) << n.error().message;
}

// Root passes every permission check, so the open is tried in a child that gives root up.
TEST_F(EvdevNodeTest, AnUnreadableNodeNamesTheNodeThePermissionAndTheFix) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to give up privileges in a child";
  std::filesystem::permissions(node_, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  const std::string out = test::as_nobody([&] {
    auto n = open_evdev_node(node_);
    return n ? std::string("opened") : n.error().message;
  });
  EXPECT_NE(out.find("cannot open " + node_), std::string::npos) << out;
  EXPECT_NE(out.find("lacks read and write permission"), std::string::npos) << out;
  EXPECT_NE(out.find("fix: install inkshape's udev rule"), std::string::npos) << out;
  EXPECT_NE(out.find("setfacl -m u:"), std::string::npos) << out;
}

}  // namespace
}  // namespace inkshape::host
