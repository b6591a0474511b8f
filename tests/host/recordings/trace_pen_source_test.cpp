#include "inkshape/host/recordings/trace_pen_source.h"

#include <chrono>

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

Recording three_events() {
  Recording r;
  r.devices.resize(1);
  r.devices[0].descriptor = {0xC0};
  r.events = {{0, 0, {1}, 1}, {0, 100000, {2}, 2}, {0, 50000, {3}, 3}, {0, 60000000, {4}, 4}};
  return r;
}

TEST(TracePenSource, AsFastAsPossibleKeepsOrderAndCapsGaps) {
  PlaybackOptions o;
  o.speed = 0;
  TracePenSource src(three_events(), o);
  std::vector<double> ts;
  for (;;) {
    const host::ReadResult r = src.read(-1);
    if (r.status == host::ReadResult::Kind::end_of_stream) break;
    ASSERT_EQ(r.status, host::ReadResult::Kind::report);
    ts.push_back(r.report.t);
  }
  ASSERT_EQ(ts.size(), 4u);
  EXPECT_DOUBLE_EQ(ts[1], 0.1);
  EXPECT_DOUBLE_EQ(ts[2], 0.1);        // time going back waits not at all
  EXPECT_DOUBLE_EQ(ts[3], 0.1 + 2.0);  // a minute's pause is cut to two seconds
}

// Behaviour, not speed: a real-time source reports a timeout when its next report is not due.
TEST(TracePenSource, RealTimeWaitsAndTimesOut) {
  Recording r;
  r.devices.resize(1);
  r.events = {{0, 0, {1}, 1}, {0, 1000000, {2}, 2}};
  TracePenSource src(r, {});
  EXPECT_EQ(src.read(0).status, host::ReadResult::Kind::report);
  EXPECT_EQ(src.read(0).status, host::ReadResult::Kind::timeout);
}

TEST(TracePenSource, DescriptorOverride) {
  PlaybackOptions o;
  o.overrides.descriptor = std::vector<std::uint8_t>{0x05, 0x0D};
  TracePenSource src(three_events(), o);
  EXPECT_EQ(src.devices()[0].report_descriptor, *o.overrides.descriptor);
}

}  // namespace
}  // namespace inkshape::host
