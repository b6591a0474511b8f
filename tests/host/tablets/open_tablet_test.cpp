#include "inkshape/host/tablets/open_tablet.h"

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

// No tablet is plugged into this machine: each kind of path reaches its own source, whose error
// names the path (README, "Using a real tablet").
TEST(OpenTablet, EachKindOfPathGoesToItsSource) {
  const auto evdev = open_tablet("/dev/input/event250", {});
  ASSERT_FALSE(evdev);
  EXPECT_NE(evdev.error().message.find("/dev/input/event250"), std::string::npos) << evdev.error().message;
  const auto hidraw = open_tablet("/dev/hidraw250", {});
  ASSERT_FALSE(hidraw);
  EXPECT_NE(hidraw.error().message.find("/dev/hidraw250"), std::string::npos) << hidraw.error().message;
  TabletOpenOptions serial;
  serial.serial = true;
  const auto link = open_tablet("/dev/ttyACM250", serial);
  ASSERT_FALSE(link);
  EXPECT_NE(link.error().message.find("/dev/ttyACM250"), std::string::npos) << link.error().message;
  EXPECT_NE(evdev.error().message, hidraw.error().message);
  EXPECT_NE(hidraw.error().message, link.error().message);
}

TEST(OpenTablet, EveryTabletIsASourceThatWaitsForThemToBePlugged) {
  const std::unique_ptr<PenSource> every = open_every_tablet({}, false);
  ASSERT_NE(every, nullptr);
  EXPECT_TRUE(every->devices().empty());
  EXPECT_EQ(every->read(10).status, ReadResult::Kind::timeout);
}

}  // namespace
}  // namespace inkshape::host
