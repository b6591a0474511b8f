#include "inkshape/host/daemon/daemon.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/contour/control_points.h"
#include "inkshape/core/io/session_json.h"
#include "inkshape/core/io/sketch_json.h"
#include "inkshape/host/recordings/recording.h"
#include "inkshape/host/daemon/scene_frames.h"
#include "inkshape/replay/synth.h"

#include "socket_client.h"
#include "hand_drawn.h"
#include "test_data.h"
#include "visitors_source.h"
#include "live_daemon.h"

namespace inkshape::host {
namespace {

using test_daemon::Clock;
using test_daemon::is_scene_end;
using test_daemon::last_mesh;
using test_daemon::LiveDaemon;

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
// away complete_after_s the drawing becomes a surface, without the input ending.
TEST(Daemon, ContourModeCompletesTheDrawingWhenThePenStaysAway) {
  LiveDaemon run("inkshape_contour_", 0.3);
  ASSERT_TRUE(run.started);
  ASSERT_TRUE(run.wait_for_op("complete"));
  // The new surface is selected: the overlay shows its hidden contours and, as handles, the four
  // control points of its two hidden pieces (seed §3.8).
  const auto by_label =
      run.overlay_labels([](const protocol::Overlay& ov) { return !ov.curves.empty() && ov.curves.back().label == 4; });
  EXPECT_EQ(by_label, (std::map<int, int>{{1, 1}, {2, 1}, {3, 1}, {4, 4}}));
  run.daemon->shutdown();
  const std::string text = run.session();
  EXPECT_NE(text.find("\"op\": \"mode\""), std::string::npos) << text.substr(0, 400);
  EXPECT_NE(text.find("\"op\": \"contour_stroke\""), std::string::npos);
  std::lock_guard lock(run.log_mutex);
  EXPECT_TRUE(std::any_of(run.log.begin(), run.log.end(), [](const std::string& m) {
    return m.find("contour_stroke") != std::string::npos && m.find("1 tee, 1 cusp") != std::string::npos;
  }));
}

// The drawing in progress reaches viewers as the overlay: the drawn contour, the hidden contours
// by their labels (the bean: 1 from the cusp to the hidden cusp, 2 on to the tee) and the hidden
// cusp's marker; a viewer that connects later gets it too.
TEST(Daemon, ContourModeSendsTheHiddenContoursAsTheOverlay) {
  LiveDaemon run("inkshape_overlay_", 0);  // only a button completes: the drawing stays in progress
  ASSERT_TRUE(run.started);
  ASSERT_TRUE(run.wait_for_op("contour_stroke"));
  EXPECT_EQ(run.overlay_labels([](const protocol::Overlay&) { return true; }),
            (std::map<int, int>{{0, 1}, {1, 1}, {2, 1}, {3, 1}}));
}

// Drawn by hand in three pieces (tests/core/hand_drawn.h), the bean's contour is one stroke once
// cleaned: the overlay shows that one (label 0) with the completion, and the pieces say they joined.
TEST(Daemon, AContourDrawnInPiecesShowsAsOneCleanedStroke) {
  const core::Sketch hand =
      core::test_hand::hand_drawn(core::parse_sketch_json(test::read_file("sketches/bean.json")), 4);
  ASSERT_EQ(hand.strokes.size(), 3u);
  LiveDaemon run("inkshape_pieces_", 0, {replay::synthesize_trace(hand)});
  ASSERT_TRUE(run.started);
  const auto by_label = run.overlay_labels([](const protocol::Overlay& ov) {
    return std::any_of(ov.curves.begin(), ov.curves.end(), [](const auto& c) { return c.label == 3; });
  });
  EXPECT_EQ(by_label, (std::map<int, int>{{0, 1}, {1, 1}, {2, 1}, {3, 1}}));
  run.daemon->shutdown();
  std::lock_guard lock(run.log_mutex);
  EXPECT_TRUE(std::any_of(run.log.begin(), run.log.end(), [](const std::string& m) {
    return m.find("stroke 2 continues strokes 0+1") != std::string::npos;
  }));
}


/// The movable control points of a drawing's configuration `alternative` (0 the best), computed
/// here, apart from the daemon.
std::vector<core::ControlPointMove> handles_of(const std::string& sketch, int alternative) {
  const core::FiguralCompletion f =
      core::complete_figure(core::parse_sketch_json(test::read_file("sketches/" + sketch + ".json")));
  return core::movable_control_points(f.configurations.at(static_cast<std::size_t>(alternative)));
}

// seed §3.8 at the pen: the cross (a bar behind an upright bar) has two completions. A viewer picks
// the second and drags one of its control points; the surface follows while dragging and the
// release puts one move in the session. The exported session, replayed on its own (as `inkshape
// run` does), gives the meshes the viewer was sent, and `inkshape run` writes the daemon's export.
TEST(Daemon, AViewerChoosesAnAlternativeAndDragsAControlPoint) {
  LiveDaemon run("inkshape_drag_", 0.3, "cross");
  ASSERT_TRUE(run.started);
  ASSERT_TRUE(run.wait_for_op("complete"));
  test::TestViewer viewer(run.options.socket);
  ASSERT_TRUE(viewer.connected());
  ASSERT_TRUE(viewer.read_until(is_scene_end));
  ASSERT_TRUE(viewer.send(protocol::Command{protocol::Command::Kind::choose_alternative, "2"}));
  ASSERT_TRUE(run.wait_for_op("choose_alternative"));
  ASSERT_TRUE(viewer.read_until(is_scene_end));
  const core::ControlPointMove h = handles_of("cross", 1).at(0);
  const auto x0 = static_cast<float>(h.position.x()), y0 = static_cast<float>(h.position.y());
  using S = protocol::HandleDrag::State;
  const std::size_t before_drag = viewer.frames.size();
  for (float k : {1.0f, 2.0f, 3.0f})
    ASSERT_TRUE(viewer.send(protocol::HandleDrag{x0 + 1, y0 + 1, x0 + 2 * k, y0 + k, S::moving}));
  // The surface follows before the release: a preview of part 1 arrives.
  ASSERT_TRUE(
      viewer.read_until([](const protocol::Frame& f) { return std::holds_alternative<protocol::MeshFrame>(f); }));
  ASSERT_TRUE(viewer.send(protocol::HandleDrag{x0 + 1, y0 + 1, x0 + 6, y0 + 3, S::released}));
  ASSERT_TRUE(run.wait_for_op("move_control_point"));
  ASSERT_TRUE(viewer.read_until(is_scene_end));
  run.daemon->shutdown();
  EXPECT_GT(viewer.frames.size(), before_drag);

  const core::Session replayed = core::replay_session(core::parse_session_json(run.session()));
  ASSERT_EQ(replayed.scene().size(), 1u);
  const core::PartId id = replayed.scene().ids().front();
  const core::ContourPayload* payload = replayed.scene().part(id).contour();
  ASSERT_NE(payload, nullptr);
  EXPECT_EQ(payload->alternative, 1);
  ASSERT_EQ(payload->moves.size(), 1u);
  EXPECT_EQ(payload->moves[0].position, Eigen::Vector2d(x0 + 6, y0 + 3));
  const protocol::MeshFrame* shown = last_mesh(viewer.frames, id);
  ASSERT_NE(shown, nullptr);
  EXPECT_EQ(*shown, mesh_frame(replayed.scene(), id));
  // `inkshape run` on the exported session writes the daemon's exported scene, byte for byte.
  const std::string out = (run.dir / "replayed.obj").string();
  const std::string command = std::string(INKSHAPE_CLI) + " run " + run.options.export_dir + "/session.json -o " + out;
  ASSERT_EQ(std::system((command + " 2>/dev/null").c_str()), 0) << command;
  EXPECT_EQ(test::read_file_abs(out), test::read_file_abs(run.options.export_dir + "/scene.obj"));
}

// seed §3.8 with the pen: after the bean is built, a stroke with the barrel held that begins on a
// handle drags that control point; its previews reach the viewer and the lift puts one move in the
// session, at the pen's last point.
TEST(Daemon, ThePenDragsAHandleWithTheBarrelHeld) {
  const core::Sketch bean = core::parse_sketch_json(test::read_file("sketches/bean.json"));
  const core::ControlPointMove h = handles_of("bean", 0).at(2);  // piece 2's control point 1
  const Eigen::Vector2d to = h.position + Eigen::Vector2d(6, -4);
  core::Sketch drag{bean.canvas, core::Mode::contour, {core::Stroke{}}};
  for (int k = 0; k <= 10; ++k) {
    const Eigen::Vector2d p = h.position + (to - h.position) * (k / 10.0);
    drag.strokes[0].points.push_back({p.x(), p.y()});
  }
  replay::SynthOptions barrel;
  barrel.barrel_strokes = {0};
  // The pen stays away between the two long enough for the bean to be built.
  LiveDaemon run("inkshape_pen_drag_", 0.3, {replay::synthesize_trace(bean), replay::synthesize_trace(drag, barrel)},
                 std::chrono::milliseconds(1000));
  ASSERT_TRUE(run.started);
  const bool moved = run.wait_for_op("move_control_point");
  if (!moved) {
    std::lock_guard lock(run.log_mutex);
    for (const auto& m : run.log) std::fprintf(stderr, "%s\n", m.c_str());
  }
  ASSERT_TRUE(moved) << run.session();
  run.daemon->shutdown();
  const core::Session replayed = core::replay_session(core::parse_session_json(run.session()));
  ASSERT_EQ(replayed.scene().size(), 1u);
  const core::ContourPayload* payload = replayed.scene().part(replayed.scene().ids().front()).contour();
  ASSERT_NE(payload, nullptr);
  ASSERT_EQ(payload->moves.size(), 1u);
  EXPECT_EQ(payload->moves[0].piece, h.piece);
  EXPECT_EQ(payload->moves[0].control, h.control);
  EXPECT_LT((payload->moves[0].position - to).norm(), 1.0);                   // the tablet's resolution
  EXPECT_EQ(run.session().find("\"op\": \"translate\""), std::string::npos);  // a handle drag, not a part drag
}

// A pen button set to next_alternative cycles the selected surface's completions (seed §3.8): the
// cross is drawn, then the barrel is clicked while hovering (its stroke is a tap: it draws nothing).
TEST(Daemon, APenButtonCyclesTheAlternatives) {
  const core::Sketch cross = core::parse_sketch_json(test::read_file("sketches/cross.json"));
  const core::Sketch tap{cross.canvas, core::Mode::contour, {core::Stroke{{{50, 50}, {51, 50}}}}};
  replay::SynthOptions barrel;
  barrel.barrel_strokes = {0};
  LiveDaemon run("inkshape_next_alt_", 0.3, {replay::synthesize_trace(cross), replay::synthesize_trace(tap, barrel)},
                 std::chrono::milliseconds(1000), "next_alternative");
  ASSERT_TRUE(run.started);
  ASSERT_TRUE(run.wait_for_op("choose_alternative"));
  run.daemon->shutdown();
  const core::Session replayed = core::replay_session(core::parse_session_json(run.session()));
  ASSERT_EQ(replayed.scene().size(), 1u);
  EXPECT_EQ(replayed.scene().part(replayed.scene().ids().front()).contour()->alternative, 1);
  EXPECT_EQ(replayed.contour_strokes().size(), 0u);  // the tap drew nothing
}

// A position that makes the hidden contour cross the outline breaks Rule 4: the viewer is told why,
// the session gets no move, and the part the viewer shows is the one it had (the point snaps back).
TEST(Daemon, ADragThatBreaksRuleFourSnapsBackWithItsReason) {
  LiveDaemon run("inkshape_snap_", 0.3);
  ASSERT_TRUE(run.started);
  ASSERT_TRUE(run.wait_for_op("complete"));
  test::TestViewer viewer(run.options.socket);
  ASSERT_TRUE(viewer.read_until(is_scene_end));
  std::string said;  // the status after the scene: one surface is "1 part"
  ASSERT_TRUE(viewer.read_until([&](const protocol::Frame& f) {
    const auto* st = std::get_if<protocol::StatusMessage>(&f);
    return st && (said = st->text).find("part") != std::string::npos;
  }));
  EXPECT_NE(said.find("1 part"), std::string::npos) << said;
  EXPECT_EQ(said.find("1 parts"), std::string::npos) << said;
  const protocol::MeshFrame before = *last_mesh(viewer.frames, 1);
  const core::ControlPointMove h = handles_of("bean", 0).at(0);  // piece 1's control point 1
  const auto x0 = static_cast<float>(h.position.x()), y0 = static_cast<float>(h.position.y());
  using S = protocol::HandleDrag::State;
  ASSERT_TRUE(viewer.send(protocol::HandleDrag{x0, y0, 560, 100, S::moving}));
  ASSERT_TRUE(viewer.send(protocol::HandleDrag{x0, y0, 560, 100, S::released}));
  ASSERT_TRUE(viewer.read_until([](const protocol::Frame& f) {
    const auto* st = std::get_if<protocol::StatusMessage>(&f);
    return st && st->text.find("rule 4") != std::string::npos;
  }));
  ASSERT_TRUE(viewer.read_until(is_scene_end));
  run.daemon->shutdown();
  EXPECT_EQ(run.session().find("move_control_point"), std::string::npos);
  EXPECT_EQ(*last_mesh(viewer.frames, 1), before);
}

}  // namespace
}  // namespace inkshape::host
