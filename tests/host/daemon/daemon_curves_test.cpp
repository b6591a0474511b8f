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
#include "test_data.h"
#include "visitors_source.h"

#include "live_daemon.h"

namespace inkshape::host {
namespace {

using test_daemon::Clock;
using test_daemon::is_scene_end;
using test_daemon::last_mesh;
using test_daemon::LiveDaemon;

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
