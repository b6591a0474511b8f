#include "inkshape/host/pen/tablet_nodes.h"

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

std::vector<std::string> paths(const std::vector<PenBackend::Found>& f) {
  std::vector<std::string> out;
  for (const auto& x : f) out.push_back(x.path);
  return out;
}

TEST(TabletNodes, ATabletWhoseHidrawPenDecodesIsReadThereOnly) {
  const auto f = choose_tablet_nodes({{"/dev/hidraw1", "HUION", 0x256c, 0x006d, 1, true}},
                                     {{"/dev/input/event9", "HUION Pen", 0x256c, 0x006d}});
  EXPECT_EQ(paths(f), (std::vector<std::string>{"/dev/hidraw1"}));
  EXPECT_EQ(f[0].key, "hidraw:256c:006d:1");
}

TEST(TabletNodes, ATabletWithoutADecodablePenIsReadThroughEvdev) {
  // A Wacom speaking its vendor protocol: its hidraw node lists no digitizer pen (or one that
  // does not decode), the kernel's wacom driver makes the evdev pen.
  const auto f = choose_tablet_nodes({{"/dev/hidraw2", "Wacom Intuos Pro M", 0x056a, 0x0357, 0, false}},
                                     {{"/dev/input/event12", "Wacom Intuos Pro M Pen", 0x056a, 0x0357}});
  EXPECT_EQ(paths(f), (std::vector<std::string>{"/dev/input/event12"}));
  EXPECT_EQ(f[0].key, "evdev:056a:0357:Wacom Intuos Pro M Pen");
  // One with no hidraw pen node at all.
  EXPECT_EQ(paths(choose_tablet_nodes({}, {{"/dev/input/event3", "Pen", 0x056a, 0x00f8}})),
            (std::vector<std::string>{"/dev/input/event3"}));
}

TEST(TabletNodes, AnUndecodableHidrawNodeWithNoEvdevTwinIsStillRead) {
  const auto f = choose_tablet_nodes(
      {{"/dev/hidraw4", "Odd", 0x1234, 0x5678, 0, false}, {"/dev/hidraw5", "Huion", 0x256c, 0x0066, 0, true}},
      {{"/dev/input/event20", "Other Pen", 0x056a, 0x00f8}});
  EXPECT_EQ(paths(f), (std::vector<std::string>{"/dev/hidraw4", "/dev/hidraw5", "/dev/input/event20"}));
}

TEST(TabletNodes, EvdevPathsAreTold) {
  EXPECT_TRUE(is_evdev_path("/dev/input/event3"));
  EXPECT_FALSE(is_evdev_path("/dev/hidraw3"));
}

}  // namespace
}  // namespace inkshape::host
