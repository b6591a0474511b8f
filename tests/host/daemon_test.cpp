#include "inkshape/host/daemon.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "inkshape/core/io/sketch_json.h"
#include "inkshape/host/recording.h"
#include "inkshape/replay/synth.h"

#include "test_data.h"

namespace inkshape::host {
namespace {

using Clock = std::chrono::steady_clock;

/// Plays a recording `rounds` times as fast as it can, with `gap` of silence (timeouts) after
/// each round: a kiosk visitor drawing, then walking away.
class RoundsSource final : public PenSource {
 public:
  RoundsSource(Recording rec, int rounds, std::chrono::milliseconds gap)
      : rec_(std::move(rec)), rounds_(rounds), gap_(gap) {
    devices_.push_back(recorded_device_info(rec_, 0));
  }
  const std::vector<DeviceInfo>& devices() const override { return devices_; }
  ReadResult read(int timeout_ms) override {
    ReadResult r;
    if (Clock::now() < quiet_until_) {
      std::this_thread::sleep_for(std::min(std::chrono::milliseconds(timeout_ms), gap_));
      return r;  // timeout
    }
    if (next_ == rec_.events.size()) {
      next_ = 0;
      done_ = ++round_ >= rounds_;
    }
    if (done_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
      return r;  // done: silence, not the end of the stream (a kiosk never ends)
    }
    const RecordedEvent& e = rec_.events[next_++];
    if (next_ == rec_.events.size()) quiet_until_ = Clock::now() + gap_;
    r.status = ReadResult::Kind::report;
    r.report.bytes = e.bytes;
    r.report.t = static_cast<double>(round_) * 100.0 + static_cast<double>(e.time_us) / 1e6;
    return r;
  }

 private:
  Recording rec_;
  std::vector<DeviceInfo> devices_;
  int rounds_, round_ = 0;
  bool done_ = false;
  std::size_t next_ = 0;
  std::chrono::milliseconds gap_;
  Clock::time_point quiet_until_{};
};

std::vector<std::string> files(const std::filesystem::path& dir, const std::string& prefix) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path().filename().string());
  return out;
}

// Three visitors, each followed by more than the idle time without the pen: each session is
// archived and the scene cleared; only the newest two archives stay.
TEST(Daemon, IdleResetArchivesTheSessionAndKeepsTheNewestArchives) {
  const auto dir = std::filesystem::temp_directory_path() / ("inkshape_idle_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const core::Sketch sketch = core::parse_sketch_json(test::read_file("sketches/two_blobs.json"));
  auto source = std::make_unique<RoundsSource>(replay::synthesize_trace(sketch), 3, std::chrono::milliseconds(1500));
  DaemonOptions o;
  o.socket = (dir / "s.sock").string();
  o.export_dir = (dir / "export").string();
  o.idle_reset_s = 0.5;
  o.archive_keep = 2;
  std::filesystem::create_directories(dir);
  Daemon d(o, [](LogLevel, const std::string&) {});
  ASSERT_TRUE(d.start(std::move(source)));
  const auto deadline = Clock::now() + std::chrono::seconds(15);
  auto wait_for = [&](auto done) {
    while (Clock::now() < deadline && !done()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    return done();
  };
  auto archived = [&] {
    auto s = files(o.export_dir, "session-");
    std::sort(s.begin(), s.end());
    return s;
  };
  // Two visitors archived...
  ASSERT_TRUE(wait_for([&] { return archived().size() == 2 && files(o.export_dir, "scene-").size() == 2; }));
  const std::vector<std::string> first_two = archived();
  // ... then the third: the oldest archive is deleted.
  ASSERT_TRUE(wait_for([&] { return archived() != first_two && archived().size() == 2; }));
  EXPECT_EQ(archived()[0], first_two[1]);
  d.shutdown();
  const auto sessions = files(o.export_dir, "session-"), scenes = files(o.export_dir, "scene-");
  EXPECT_EQ(sessions.size(), 2u);
  EXPECT_EQ(scenes.size(), 2u);
  for (const std::string& s : sessions) {
    const std::string text = test::read_file_abs((std::filesystem::path(o.export_dir) / s).string());
    EXPECT_NE(text.find("\"op\": \"stroke\""), std::string::npos) << s;  // a visitor's strokes
  }
  // The live session was cleared: what is left to export is an empty scene.
  const std::string live = test::read_file_abs(o.export_dir + "/session.json");
  EXPECT_EQ(live.find("\"op\": \"stroke\""), std::string::npos) << live;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace inkshape::host
