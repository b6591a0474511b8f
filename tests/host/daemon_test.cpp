#include "inkshape/host/daemon.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "inkshape/core/io/sketch_json.h"
#include "inkshape/host/recording.h"
#include "inkshape/replay/synth.h"

#include "socket_client.h"
#include "test_data.h"
#include "visitors_source.h"

namespace inkshape::host {
namespace {

using Clock = std::chrono::steady_clock;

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
  const host::Recording visitor = replay::synthesize_trace(sketch);
  auto source = std::make_unique<test::VisitorsSource>(std::vector<host::Recording>{visitor, visitor, visitor},
                                                       std::chrono::milliseconds(1500));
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

// Contour mode live (seed ch. 3): each pen-up adds a visible contour, and once the pen has been
// away complete_after_s the drawing becomes a surface, without the input ending (a tablet's never
// does).
TEST(Daemon, ContourModeCompletesTheDrawingWhenThePenStaysAway) {
  const auto dir = std::filesystem::temp_directory_path() / ("inkshape_contour_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const core::Sketch sketch = core::parse_sketch_json(test::read_file("sketches/bean.json"));
  auto source = std::make_unique<test::VisitorsSource>(std::vector<host::Recording>{replay::synthesize_trace(sketch)},
                                                       std::chrono::milliseconds(100));
  DaemonOptions o;
  o.socket = (dir / "s.sock").string();
  o.export_dir = (dir / "export").string();
  o.mode = "contour";
  o.complete_after_s = 0.3;
  std::filesystem::create_directories(dir);
  std::vector<std::string> log;
  std::mutex log_mutex;
  Daemon d(o, [&](LogLevel, const std::string& m) {
    std::lock_guard lock(log_mutex);
    log.push_back(m);
  });
  ASSERT_TRUE(d.start(std::move(source)));
  const auto deadline = Clock::now() + std::chrono::seconds(15);
  auto session = [&] {
    std::error_code ec;
    return std::filesystem::exists(o.export_dir + "/session.json", ec)
               ? test::read_file_abs(o.export_dir + "/session.json")
               : std::string();
  };
  while (Clock::now() < deadline && session().find("\"op\": \"complete\"") == std::string::npos)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  // The new surface is selected: the overlay shows its hidden contours and, as handles, the four
  // control points of its two hidden pieces (seed §3.8).
  const int fd = test::connect_unix(o.socket);
  ASSERT_GE(fd, 0);
  const auto frames = test::read_frames_until(fd, [](const protocol::Frame& f) {
    const auto* ov = std::get_if<protocol::Overlay>(&f);
    return ov && !ov->curves.empty() && ov->curves.back().label == 4;
  });
  ::close(fd);
  d.shutdown();
  ASSERT_FALSE(frames.empty());
  ASSERT_TRUE(std::holds_alternative<protocol::Overlay>(frames.back()));
  std::map<int, int> by_label;
  for (const auto& c : std::get<protocol::Overlay>(frames.back()).curves) ++by_label[c.label];
  EXPECT_EQ(by_label, (std::map<int, int>{{1, 1}, {2, 1}, {3, 1}, {4, 4}}));
  const std::string text = session();
  EXPECT_NE(text.find("\"op\": \"mode\""), std::string::npos) << text.substr(0, 400);
  EXPECT_NE(text.find("\"op\": \"contour_stroke\""), std::string::npos);
  EXPECT_NE(text.find("\"op\": \"complete\""), std::string::npos);
  std::lock_guard lock(log_mutex);
  EXPECT_TRUE(std::any_of(log.begin(), log.end(), [](const std::string& m) {
    return m.find("contour_stroke") != std::string::npos && m.find("1 tees, 1 cusps") != std::string::npos;
  }));
  std::filesystem::remove_all(dir);
}

// The drawing in progress reaches viewers as the overlay: the drawn contour, the hidden contours
// by their labels (the bean: 1 from the cusp to the hidden cusp, 2 on to the tee) and the hidden
// cusp's marker; a viewer that connects later gets it too.
TEST(Daemon, ContourModeSendsTheHiddenContoursAsTheOverlay) {
  const auto dir = std::filesystem::temp_directory_path() / ("inkshape_overlay_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const core::Sketch sketch = core::parse_sketch_json(test::read_file("sketches/bean.json"));
  auto source = std::make_unique<test::VisitorsSource>(std::vector<host::Recording>{replay::synthesize_trace(sketch)},
                                                       std::chrono::milliseconds(100));
  DaemonOptions o;
  o.socket = (dir / "s.sock").string();
  o.export_dir = (dir / "export").string();
  o.mode = "contour";
  o.complete_after_s = 0;  // only a button completes: the drawing stays in progress
  std::filesystem::create_directories(dir);
  Daemon d(o, [](LogLevel, const std::string&) {});
  ASSERT_TRUE(d.start(std::move(source)));
  const auto deadline = Clock::now() + std::chrono::seconds(15);
  auto drawn = [&] {
    std::error_code ec;
    return std::filesystem::exists(o.export_dir + "/session.json", ec) &&
           test::read_file_abs(o.export_dir + "/session.json").find("contour_stroke") != std::string::npos;
  };
  while (Clock::now() < deadline && !drawn()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(drawn());
  const int fd = test::connect_unix(o.socket);
  ASSERT_GE(fd, 0);
  const std::vector<protocol::Frame> frames = test::read_frames_until(
      fd, [](const protocol::Frame& f) { return std::holds_alternative<protocol::Overlay>(f); });
  ::close(fd);
  d.shutdown();
  ASSERT_FALSE(frames.empty());
  ASSERT_TRUE(std::holds_alternative<protocol::Overlay>(frames.back()));
  std::map<int, int> by_label;
  for (const auto& c : std::get<protocol::Overlay>(frames.back()).curves) ++by_label[c.label];
  EXPECT_EQ(by_label, (std::map<int, int>{{0, 1}, {1, 1}, {2, 1}, {3, 1}}));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace inkshape::host
