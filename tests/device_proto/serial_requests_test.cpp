#include "inkshape/device_proto/serial_requests.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "inkshape/device_proto/capabilities_report.h"
#include "inkshape/device_proto/report_descriptor.h"

namespace inkshape::device_proto {
namespace {

struct Answer {
  Frame frame;
  LinkAction action = LinkAction::none;
};

Answer ask(TabletApp& app, FrameKind kind, std::vector<std::uint8_t> data = {}, const LinkStats& stats = {}) {
  std::uint8_t req[kMaxFrameSize], out[kMaxFrameSize];
  std::size_t n = 0;
  EXPECT_EQ(encode_frame(static_cast<std::uint8_t>(kind), data, req, &n), Status::ok);
  FrameDecoder d;
  for (std::size_t i = 0; i < n; ++i) d.push(req[i]);
  Frame request;
  EXPECT_TRUE(d.next(request));
  Answer a;
  EXPECT_EQ(answer_request(request, app, stats, out, &n, &a.action), Status::ok);
  FrameDecoder back;
  for (std::size_t i = 0; i < n; ++i) back.push(out[i]);
  EXPECT_TRUE(back.next(a.frame));
  return a;
}

TEST(SerialRequests, TheDescriptorComesWholeInChunks) {
  TabletApp app;
  const auto want = report_descriptor();
  std::vector<std::uint8_t> got;
  while (got.size() < want.size()) {
    const Answer a = ask(app, FrameKind::get_descriptor,
                         {static_cast<std::uint8_t>(got.size()), static_cast<std::uint8_t>(got.size() >> 8)});
    ASSERT_EQ(a.frame.kind, answer_kind(FrameKind::get_descriptor));
    ASSERT_GE(a.frame.size, 5);
    EXPECT_EQ(a.frame.data[0] | (a.frame.data[1] << 8), static_cast<int>(want.size()));
    EXPECT_EQ(a.frame.data[2] | (a.frame.data[3] << 8), static_cast<int>(got.size()));
    EXPECT_LE(a.frame.size - 4u, kDescriptorChunk);
    got.insert(got.end(), a.frame.data + 4, a.frame.data + a.frame.size);
  }
  EXPECT_EQ(got, std::vector<std::uint8_t>(want.begin(), want.end()));
  const Answer past = ask(app, FrameKind::get_descriptor, {0xFF, 0x00});
  EXPECT_EQ(past.frame.kind, static_cast<std::uint8_t>(FrameKind::error));
  EXPECT_EQ(past.frame.data[1], static_cast<std::uint8_t>(Status::value_out_of_range));
}

TEST(SerialRequests, FeaturesStartStopIdentityAndStats) {
  TabletApp app({200, 10, 2, 0x0100});
  const Answer caps = ask(app, FrameKind::get_feature, {kCapabilitiesReportId});
  ASSERT_EQ(caps.frame.kind, answer_kind(FrameKind::get_feature));
  Capabilities c;
  ASSERT_EQ(decode_capabilities(caps.frame.bytes(), c), Status::ok);
  c.report_rate_hz = 1000;
  std::vector<std::uint8_t> set(kCapabilitiesReportSize);
  (void)encode_capabilities(c, set);
  EXPECT_EQ(ask(app, FrameKind::set_feature, set).frame.kind, answer_kind(FrameKind::set_feature));
  EXPECT_EQ(app.report_rate_hz(), 1000);

  EXPECT_EQ(ask(app, FrameKind::start).action, LinkAction::started);
  EXPECT_TRUE(app.streaming());
  EXPECT_EQ(ask(app, FrameKind::start).action, LinkAction::none);  // a repeated start restarts nothing
  EXPECT_EQ(ask(app, FrameKind::stop).action, LinkAction::stopped);
  EXPECT_FALSE(app.streaming());

  const Answer id = ask(app, FrameKind::get_identity);
  ASSERT_GE(id.frame.size, 6);
  EXPECT_EQ(id.frame.data[0] | (id.frame.data[1] << 8), kVendorId);
  EXPECT_EQ(id.frame.data[2] | (id.frame.data[3] << 8), kProductId);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(id.frame.data + 6), id.frame.size - 6u), kProductName);

  const LinkStats stats{1, 2, 3, 4, 5, 6, 25'000'000};
  LinkStats back;
  ASSERT_EQ(decode_link_stats(ask(app, FrameKind::get_stats, {}, stats).frame.bytes(), back), Status::ok);
  EXPECT_EQ(back.reports, 1u);
  EXPECT_EQ(back.work_ticks_max, 6u);
  EXPECT_EQ(back.clock_hz, 25'000'000u);
}

TEST(SerialRequests, MalformedAndUnknownRequestsGetAnError) {
  TabletApp app;
  const Answer unknown = ask(app, static_cast<FrameKind>(0x33));
  EXPECT_EQ(unknown.frame.kind, static_cast<std::uint8_t>(FrameKind::error));
  EXPECT_EQ(unknown.frame.data[0], 0x33);
  EXPECT_EQ(unknown.frame.data[1], static_cast<std::uint8_t>(Status::unknown_request));
  EXPECT_EQ(ask(app, FrameKind::get_feature, {}).frame.data[1], static_cast<std::uint8_t>(Status::wrong_length));
  EXPECT_EQ(ask(app, FrameKind::get_descriptor, {0}).frame.data[1], static_cast<std::uint8_t>(Status::wrong_length));
  EXPECT_EQ(ask(app, FrameKind::set_feature, {1, 2}).frame.data[1], static_cast<std::uint8_t>(Status::wrong_length));
}

}  // namespace
}  // namespace inkshape::device_proto
