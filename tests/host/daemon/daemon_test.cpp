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
#include "inkshape/core/scene/curve_operations.h"
#include "inkshape/core/scene/curve_parts.h"
#include "inkshape/host/daemon/curve_overlay.h"
#include "inkshape/host/daemon/curve_pen.h"
#include "inkshape/host/recordings/recording.h"
#include "inkshape/host/daemon/scene_frames.h"
#include "inkshape/replay/synth.h"

#include "socket_client.h"
#include "hand_drawn.h"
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

/// A live daemon in a folder of its own (export folder and socket) whose pen draws `visitors`, by
/// default in contour mode: the bean drawn once, then never the pen again (a tablet's input never
/// ends).
struct LiveDaemon {
  std::filesystem::path dir;
  DaemonOptions options;
  std::vector<std::string> log;
  std::mutex log_mutex;
  std::unique_ptr<Daemon> daemon;

  LiveDaemon(const std::string& name, double complete_after_s, const std::string& sketch = "bean")
      : LiveDaemon(
            name, complete_after_s,
            {replay::synthesize_trace(core::parse_sketch_json(test::read_file("sketches/" + sketch + ".json")))}) {}
  /// The daemon fed `visitors`, `gap` apart (the pen away all that time).
  LiveDaemon(const std::string& name, double complete_after_s, std::vector<host::Recording> visitors,
             std::chrono::milliseconds gap = std::chrono::milliseconds(100), const std::string& barrel = "drag",
             const std::string& mode = "contour")
      : dir(std::filesystem::temp_directory_path() / (name + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    options.socket = (dir / "s.sock").string();
    options.export_dir = (dir / "export").string();
    options.mode = mode;
    options.complete_after_s = complete_after_s;
    options.barrel = barrel;
    daemon = std::make_unique<Daemon>(options, [this](LogLevel, const std::string& m) {
      std::lock_guard lock(log_mutex);
      log.push_back(m);
    });
    auto pen = std::make_unique<test::VisitorsSource>(std::move(visitors), gap);
    source = pen.get();
    started = static_cast<bool>(daemon->start(std::move(pen)));
  }
  ~LiveDaemon() {
    daemon.reset();
    std::filesystem::remove_all(dir);
  }
  std::string session() const {
    std::error_code ec;
    const std::string path = options.export_dir + "/session.json";
    return std::filesystem::exists(path, ec) ? test::read_file_abs(path) : std::string();
  }
  /// Waits up to 15 s for the exported session to name the operation.
  bool wait_for_op(const std::string& op) const {
    const auto deadline = Clock::now() + std::chrono::seconds(15);
    const std::string key = "\"op\": \"" + op + "\"";
    while (Clock::now() < deadline && session().find(key) == std::string::npos)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    return session().find(key) != std::string::npos;
  }
  /// A viewer connecting now: the curves per label of the first overlay it gets that `done` accepts.
  std::map<int, int> overlay_labels(const std::function<bool(const protocol::Overlay&)>& done) const {
    const int fd = test::connect_unix(options.socket);
    if (fd < 0) return {};
    const auto frames = test::read_frames_until(fd, [&](const protocol::Frame& f) {
      const auto* ov = std::get_if<protocol::Overlay>(&f);
      return ov && done(*ov);
    });
    ::close(fd);
    std::map<int, int> by_label;
    if (!frames.empty() && std::holds_alternative<protocol::Overlay>(frames.back()))
      for (const auto& c : std::get<protocol::Overlay>(frames.back()).curves) ++by_label[c.label];
    return by_label;
  }
  bool started = false;
  test::VisitorsSource* source = nullptr;  // owned by the daemon
};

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

/// The last mesh frame of `part` among a viewer's frames.
const protocol::MeshFrame* last_mesh(const std::vector<protocol::Frame>& frames, std::uint32_t part) {
  const protocol::MeshFrame* last = nullptr;
  for (const auto& f : frames)
    if (const auto* m = std::get_if<protocol::MeshFrame>(&f); m && m->part == part) last = m;
  return last;
}

bool is_scene_end(const protocol::Frame& f) { return std::holds_alternative<protocol::SceneEnd>(f); }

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

/// The exported session's operations, once it has `n` of them (up to 20 s); fewer on a timeout.
std::vector<core::Operation> wait_for_operations(const LiveDaemon& run, std::size_t n) {
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  std::vector<core::Operation> ops;
  while (Clock::now() < deadline) {
    try {
      ops = core::parse_session_json(run.session()).operations;
    } catch (const std::exception&) {
      ops.clear();  // not written yet, or written as we read
    }
    if (ops.size() >= n) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return ops;
}

std::vector<std::string> names(const std::vector<core::Operation>& ops) {
  std::vector<std::string> out;
  for (const auto& op : ops) out.push_back(core::operation_name(op));
  return out;
}

/// A camera frame of a world-to-view rotation, as inkshape-view sends it.
protocol::ViewCamera camera_frame(const Eigen::Matrix3d& r) {
  protocol::ViewCamera c;
  for (int i = 0; i < 9; ++i) c.rotation[static_cast<std::size_t>(i)] = static_cast<float>(r(i / 3, i % 3));
  return c;
}

/// A view turned by `pitch` degrees about x (the viewer's orbit: Rx(pitch) Ry(yaw)).
core::Camera turned(double pitch_deg) {
  core::Camera c;
  c.view.rotation = Eigen::AngleAxisd(pitch_deg * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return c;
}

core::Sketch one_stroke(const std::vector<Eigen::Vector2d>& points) {
  core::Sketch s{{}, core::Mode::blobs, {core::Stroke{}}};
  for (const Eigen::Vector2d& p : points) s.strokes[0].points.push_back({p.x(), p.y()});
  return s;
}

/// The lizard's tail at the pen (seed ch. 5, Figures 5.5-5.6): a body blob, a tail backbone drawn
/// from it, the view turned 70° and the tail redrawn along the epipolar lines with a bump out of its
/// plane, a tap for a section, the view turned to face it, a round section, then the complete
/// command twice: the tail becomes a cylinder, then merges with the body.
struct TailAtThePen {
  static constexpr int kTail = 40;
  static Eigen::Vector3d tail(double u) {  // the tail as it should come out, world units
    const core::View v{};
    const Eigen::Vector3d p = v.canvas_to_world(530 + 300 * u, 384 - 30 * std::sin(2 * M_PI * u));
    return p + Eigen::Vector3d(0, 0, 0.8 * std::sin(M_PI * u));
  }
  static std::vector<Eigen::Vector2d> seen(const core::Camera& c) {
    std::vector<Eigen::Vector2d> out;
    for (int k = 0; k <= kTail; ++k) out.push_back(c.project(tail(k / double(kTail))).head<2>());
    return out;
  }
  static std::vector<Eigen::Vector2d> body() {
    std::vector<Eigen::Vector2d> out;
    for (int k = 0; k <= 64; ++k)
      out.emplace_back(400 + 160 * std::cos(2 * M_PI * k / 64), 384 + 100 * std::sin(2 * M_PI * k / 64));
    return out;
  }
};

const protocol::Overlay* overlay_with(const protocol::Frame& f, std::uint8_t label) {
  const auto* ov = std::get_if<protocol::Overlay>(&f);
  if (!ov) return nullptr;
  for (const auto& c : ov->curves)
    if (c.label == label) return ov;
  return nullptr;
}

bool status_says(const protocol::Frame& f, const std::string& words) {
  const auto* st = std::get_if<protocol::StatusMessage>(&f);
  return st && st->text.find(words) != std::string::npos;
}

std::size_t count_label(const protocol::Overlay& ov, std::uint8_t label) {
  return static_cast<std::size_t>(
      std::count_if(ov.curves.begin(), ov.curves.end(), [&](const auto& c) { return c.label == label; }));
}

/// Mean distance from a curve's points to the tail it should be (dense samples of it).
double mean_distance_to_tail(const std::vector<Eigen::Vector3d>& curve) {
  double sum = 0;
  for (const Eigen::Vector3d& p : curve) {
    double best = INFINITY;
    for (int k = 0; k <= 2000; ++k) best = std::min(best, (TailAtThePen::tail(k / 2000.0) - p).norm());
    sum += best;
  }
  return sum / static_cast<double>(curve.size());
}

/// A view looking along `t` (the eye on -t's side is as good): rows right, up, toward the eye.
Eigen::Matrix3d looking_along(const Eigen::Vector3d& t) {
  Eigen::Matrix3d r;
  r.row(2) = t.normalized().transpose();
  r.row(0) = Eigen::Vector3d::UnitY().cross(t).normalized().transpose();
  r.row(1) = r.row(2).cross(r.row(0));
  return r;
}

double polygon_area(const protocol::Overlay::Curve& c) {
  double a = 0;
  for (std::size_t i = 0; i + 1 < c.points.size(); ++i)
    a += c.points[i][0] * c.points[i + 1][1] - c.points[i + 1][0] * c.points[i][1];
  return std::abs(a) / 2;
}

core::Stroke stroke_of(const std::vector<Eigen::Vector2d>& points) { return one_stroke(points).strokes[0]; }

/// The daemon's tail session (its export) checked on its own: replayed it gives the meshes the
/// viewer was sent and `inkshape run` writes the daemon's export; its redraw recovered the tail
/// within 1 % of its length without moving the curve in the view it was first drawn in; and the
/// same script run from the exact strokes gives the same shape.
void expect_tail_session(const LiveDaemon& run, const std::vector<core::Operation>& ops,
                         const std::vector<std::vector<Eigen::Vector2d>>& strokes, const core::Camera& side,
                         const core::Camera& facing, const std::vector<protocol::Frame>& shown) {
  const core::Session replayed = core::replay_session(core::parse_session_json(run.session()));
  ASSERT_EQ(replayed.scene().size(), 1u);
  const core::PartId merged = replayed.scene().ids().front();
  ASSERT_NE(last_mesh(shown, merged), nullptr);
  EXPECT_EQ(*last_mesh(shown, merged), mesh_frame(replayed.scene(), merged));
  const std::string out = (run.dir / "replayed.obj").string();
  const std::string command = std::string(INKSHAPE_CLI) + " run " + run.options.export_dir + "/session.json -o " + out;
  ASSERT_EQ(std::system((command + " 2>/dev/null").c_str()), 0) << command;
  EXPECT_EQ(test::read_file_abs(out), test::read_file_abs(run.options.export_dir + "/scene.obj"));

  core::Session drawn, redrawn;  // after the backbone, after its redraw
  for (std::size_t i = 0; i < 4; ++i) drawn.apply(ops[i]);
  for (std::size_t i = 0; i < 6; ++i) redrawn.apply(ops[i]);
  const std::vector<Eigen::Vector3d> before = core::world_curve(drawn.scene(), 2),
                                     after = core::world_curve(redrawn.scene(), 2);
  ASSERT_EQ(before.size(), after.size());
  double length = 0, moved = 0;
  for (int k = 1; k <= 2000; ++k)
    length += (TailAtThePen::tail(k / 2000.0) - TailAtThePen::tail((k - 1) / 2000.0)).norm();
  for (std::size_t i = 0; i < before.size(); ++i)
    moved = std::max(moved, (core::Camera{}.project(after[i]) - core::Camera{}.project(before[i])).head<2>().norm());
  EXPECT_LT(mean_distance_to_tail(after), 0.01 * length);
  EXPECT_LT(moved, 0.5);

  // The script, from the exact strokes: the section at the point the tap picks in it.
  core::Session script;
  script.apply(core::op::StrokeOp{stroke_of(strokes[0])});
  script.apply(core::op::ModeOp{core::Mode::curves});
  script.apply(core::op::CurveStroke{stroke_of(strokes[1])});
  script.apply(core::op::ViewOp{side.view.rotation});
  script.apply(core::op::Redraw{2, stroke_of(strokes[2])});
  const std::optional<CurvePoint> at = curve_point_at(script.scene(), 2, side, strokes[3].front());
  ASSERT_TRUE(at);
  script.apply(core::op::ViewOp{facing.view.rotation});
  script.apply(core::op::CrossSectionOp{2, at->point, stroke_of(strokes[3 + 1])});
  script.apply(core::op::Cylinder{2});
  script.apply(core::op::Merge{{1, 2}});
  ASSERT_EQ(script.scene().size(), 1u);
  const core::Mesh a = replayed.scene().part(merged).mesh().transformed(replayed.scene().world_transform(merged));
  const core::PartId id = script.scene().ids().front();
  const core::Mesh b = script.scene().part(id).mesh().transformed(script.scene().world_transform(id));
  EXPECT_NEAR(core::mesh_volume(a), core::mesh_volume(b), 0.03 * core::mesh_volume(b));
  EXPECT_LT((a.bounds().first - b.bounds().first).norm(), 0.05);
  EXPECT_LT((a.bounds().second - b.bounds().second).norm(), 0.05);
}

// seed ch. 5 at the pen, end to end: the viewer's camera reaches the daemon, the epipolar lines
// come back as the overlay, the status line names what each stroke will do, and the pen's strokes
// become a backbone, its redraw, a section; the complete command makes the cylinder and merges it.
// The exported session replayed (as `inkshape run` does) gives the daemon's meshes; the same
// script run in-process, from the exact strokes, gives the same shape.
TEST(Daemon, CurvesModeAtThePenMakesATailThatMergesWithTheBody) {
  using T = TailAtThePen;
  const core::Camera front{}, side = turned(70);
  const double u_section = 0.1;
  const Eigen::Vector3d tangent = (T::tail(u_section + 1e-4) - T::tail(u_section - 1e-4)).normalized();
  core::Camera facing;
  facing.view.rotation = looking_along(tangent);
  const Eigen::Vector2d tap = side.project(T::tail(u_section)).head<2>();
  const Eigen::Vector2d centre = facing.project(T::tail(u_section)).head<2>();
  std::vector<Eigen::Vector2d> ring;
  for (int k = 0; k <= 48; ++k)
    ring.push_back(centre + 25 * Eigen::Vector2d(std::cos(2 * M_PI * k / 48), std::sin(2 * M_PI * k / 48)));
  const std::vector<core::Sketch> strokes = {one_stroke(T::body()), one_stroke(T::seen(front)),
                                             one_stroke(T::seen(side)), one_stroke({tap, tap + Eigen::Vector2d(1, 0)}),
                                             one_stroke(ring)};
  std::vector<host::Recording> visitors;
  for (const core::Sketch& k : strokes) visitors.push_back(replay::synthesize_trace(k));
  LiveDaemon run("inkshape_curves_", 0, std::move(visitors), std::chrono::milliseconds(-1), "drag", "blobs");
  ASSERT_TRUE(run.started);
  test::TestViewer viewer(run.options.socket);
  ASSERT_TRUE(viewer.connected());
  using C = protocol::Command;

  run.source->release();  // the body
  ASSERT_EQ(wait_for_operations(run, 1).size(), 1u);
  for (int k = 0; k < 2; ++k) ASSERT_TRUE(viewer.send(C{C::Kind::mode, "next"}));  // blobs, contour, curves
  ASSERT_EQ(wait_for_operations(run, 3).size(), 3u);
  run.source->release();  // the backbone
  ASSERT_EQ(wait_for_operations(run, 4).size(), 4u);
  ASSERT_TRUE(
      viewer.read_until([](const auto& f) { return status_says(f, "next stroke: a new curve; turn the view"); }));

  // The orbit: the lines come back, one per point of the curve, and the next stroke is a redraw.
  ASSERT_TRUE(viewer.send(camera_frame(side.view.rotation)));
  ASSERT_TRUE(viewer.read_until([](const auto& f) { return overlay_with(f, overlay_label::epipolar_line); }));
  const protocol::Overlay lines = std::get<protocol::Overlay>(viewer.frames.back());
  ASSERT_EQ(count_label(lines, overlay_label::curve), 1u);
  const std::size_t points = std::find_if(lines.curves.begin(), lines.curves.end(), [](const auto& c) {
                               return c.label == overlay_label::curve;
                             })->points.size();
  EXPECT_GT(points, 20u);
  EXPECT_EQ(count_label(lines, overlay_label::epipolar_line), points);
  ASSERT_TRUE(viewer.read_until([](const auto& f) { return status_says(f, "next stroke: redraw curve 2"); }));
  run.source->release();  // the redraw
  const std::vector<core::Operation> redrawn = wait_for_operations(run, 6);
  ASSERT_EQ(names(redrawn), (std::vector<std::string>{"stroke", "mode", "mode", "curve", "view", "redraw"}));

  // A tap on the curve: the section's square shows; the view turns to face it; the section.
  run.source->release();
  ASSERT_TRUE(
      viewer.read_until([](const auto& f) { return status_says(f, "next stroke: a cross-section of curve 2"); }));
  ASSERT_TRUE(viewer.send(camera_frame(facing.view.rotation)));
  const double face_on = std::pow(2 * kSectionSquareHalf * 1024 / 6.0, 2);
  ASSERT_TRUE(viewer.read_until([&](const auto& f) {
    const protocol::Overlay* ov = overlay_with(f, overlay_label::section_plane);
    return ov && polygon_area(ov->curves.back()) > 0.9 * face_on;
  }));
  run.source->release();
  ASSERT_EQ(wait_for_operations(run, 8).size(), 8u);
  ASSERT_TRUE(viewer.send(C{C::Kind::complete, ""}));  // the cylinder
  ASSERT_EQ(wait_for_operations(run, 9).size(), 9u);
  ASSERT_TRUE(viewer.send(C{C::Kind::complete, ""}));  // merged with the body
  const std::vector<core::Operation> ops = wait_for_operations(run, 10);
  ASSERT_TRUE(viewer.read_until([](const protocol::Frame& f) {
    const auto* e = std::get_if<protocol::SceneEnd>(&f);
    return e && e->parts == 1;  // the merged part
  }));
  run.daemon->shutdown();
  ASSERT_EQ(names(ops), (std::vector<std::string>{"stroke", "mode", "mode", "curve", "view", "redraw", "view",
                                                  "cross_section", "cylinder", "merge"}));
  expect_tail_session(run, ops, {T::body(), T::seen(front), T::seen(side), {tap}, ring}, side, facing, viewer.frames);
}

// An orbit enters the session only with a stroke drawn in it: the pen's undo after an orbit takes
// back the curve, not a view.
TEST(Daemon, ThePensUndoAfterAnOrbitTakesBackTheCurve) {
  replay::SynthOptions barrel;
  barrel.barrel_strokes = {0};
  const core::Sketch tap = one_stroke({{60, 60}, {61, 60}});
  LiveDaemon run("inkshape_orbit_undo_", 0,
                 {replay::synthesize_trace(one_stroke(TailAtThePen::seen({}))), replay::synthesize_trace(tap, barrel)},
                 std::chrono::milliseconds(-1), "undo", "curves");
  ASSERT_TRUE(run.started);
  test::TestViewer viewer(run.options.socket);
  run.source->release();
  ASSERT_EQ(wait_for_operations(run, 2).size(), 2u);
  ASSERT_TRUE(viewer.send(camera_frame(turned(40).view.rotation)));
  ASSERT_TRUE(viewer.read_until([](const auto& f) { return status_says(f, "next stroke: redraw curve 1"); }));
  run.source->release();  // the barrel clicked: undo
  const std::vector<core::Operation> ops = wait_for_operations(run, 3);
  run.daemon->shutdown();
  EXPECT_EQ(names(ops), (std::vector<std::string>{"mode", "curve", "undo"}));
  EXPECT_EQ(core::replay_session(core::parse_session_json(run.session())).scene().size(), 0u);
}

// seed §5.1.2's shear at the pen: after the view turned, a barrel drag from the middle of the curve
// shows the sheared curve as the pen moves, and the lift makes it one shear of the session.
TEST(Daemon, ABarrelDragShearsTheCurveAndShowsItAsThePenMoves) {
  const core::Camera front{}, side = turned(40);
  const std::vector<Eigen::Vector2d> drawn = TailAtThePen::seen(front);
  const Eigen::Vector2d from = side.project(front.on_view_plane(drawn[20])).head<2>();
  std::vector<Eigen::Vector2d> drag;
  for (int k = 0; k <= 10; ++k) drag.push_back(from + Eigen::Vector2d(0, -4.0 * k));
  replay::SynthOptions barrel;
  barrel.barrel_strokes = {0};
  LiveDaemon run("inkshape_shear_", 0,
                 {replay::synthesize_trace(one_stroke(drawn)), replay::synthesize_trace(one_stroke(drag), barrel)},
                 std::chrono::milliseconds(-1), "drag", "curves");
  ASSERT_TRUE(run.started);
  test::TestViewer viewer(run.options.socket);
  run.source->release();
  ASSERT_EQ(wait_for_operations(run, 2).size(), 2u);
  ASSERT_TRUE(viewer.send(camera_frame(side.view.rotation)));
  ASSERT_TRUE(viewer.read_until([](const auto& f) { return status_says(f, "next stroke: redraw curve 1"); }));
  const protocol::Overlay before =
      std::get<protocol::Overlay>(*std::find_if(viewer.frames.rbegin(), viewer.frames.rend(),
                                                [](const auto& f) { return overlay_with(f, overlay_label::curve); }));
  run.source->release();
  const std::vector<core::Operation> ops = wait_for_operations(run, 4);
  ASSERT_EQ(names(ops), (std::vector<std::string>{"mode", "curve", "view", "shear"}));
  ASSERT_TRUE(viewer.read_until(is_scene_end));
  run.daemon->shutdown();
  // A preview came before the shear: the curve moved, with the lines it moves along.
  const auto previews = std::count_if(viewer.frames.begin(), viewer.frames.end(), [&](const protocol::Frame& f) {
    const protocol::Overlay* ov = overlay_with(f, overlay_label::curve);
    return ov && !(*ov == before) && count_label(*ov, overlay_label::epipolar_line) > 0;
  });
  EXPECT_GE(previews, 1);
  const auto& shear = std::get<core::op::Shear>(ops[3]);
  core::Session drawn_curve;
  for (std::size_t i = 0; i < 3; ++i) drawn_curve.apply(ops[i]);
  const auto points = core::world_curve(drawn_curve.scene(), 1);
  ASSERT_LT(static_cast<std::size_t>(shear.point), points.size());
  // The point the drag began on, and where the pen lifted (the tablet's resolution).
  EXPECT_LT((side.project(points[static_cast<std::size_t>(shear.point)]).head<2>() - from).norm(), kCurvePickRadius);
  EXPECT_LT((shear.to - drag.back()).norm(), 1.0);
}

}  // namespace
}  // namespace inkshape::host
