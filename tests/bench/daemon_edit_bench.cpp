// Live-path latencies of the daemon's edits, in-process (host::Daemon) with a real socket client
// (daemon_bench_support.h), the pen played at its real 200 Hz:
//  - contour mode: pen-up of the bean -> the overlay of its hidden contours received;
//  - a hidden control point's drag (seed §3.8): one position sent -> the new surface received, and
//    a burst of positions at the pen's rate -> the surface of the last one received (coalescing);
//  - curves mode: pen-up of a 200-point backbone, or of its redraw from a turned view -> the overlay
//    with the new curve received (seed ch. 5).
#include <benchmark/benchmark.h>

#include "daemon_bench_support.h"

namespace {

using namespace inkshape;
using namespace inkshape::daemon_bench;

// Contour mode (seed §3.4): pen-up of the bean's stroke -> the overlay with its hidden contours
// received by the viewer (the drawing is completed at once). An undo from the viewer clears the
// drawing between iterations.
void BM_PenUpToContourOverlay(benchmark::State& state) {
  const auto [dev, reports] = played(replay::synthesize_trace(bundled_sketch("bean"), {}));
  BenchDaemon d("c", dev);
  if (!d.started) return state.SkipWithError("daemon did not start");
  QueueSource* src = d.src;
  const int fd = connect_to(d.socket);
  protocol::FrameReader reader;
  // Frames until `done` holds for one; the time of the pen-up report before it.
  auto receive_until = [&](auto done, Clock::time_point& pen_up) -> bool {
    while (true) {
      std::uint8_t buf[1 << 16];
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) return false;
      const Clock::time_point now = Clock::now();
      reader.feed(std::span(buf, static_cast<std::size_t>(n)));
      while (true) {
        auto f = reader.next();
        if (!f || !f->has_value()) break;
        if (auto* ink = std::get_if<protocol::Ink>(&**f); ink && ink->state == protocol::Ink::State::ended)
          pen_up = src->last_before(now);
        if (done(**f)) {
          pen_up = pen_up == Clock::time_point{} ? now : pen_up;
          state.SetIterationTime(std::chrono::duration<double>(now - pen_up).count());
          return true;
        }
      }
    }
  };
  std::vector<double> ms;
  for (auto _ : state) {
    src->push(reports);
    Clock::time_point pen_up{};
    const bool ok = receive_until(
        [](const protocol::Frame& f) {
          const auto* ov = std::get_if<protocol::Overlay>(&f);
          return ov && ov->curves.size() > 1;
        },
        pen_up);
    if (!ok) {
      state.SkipWithError("connection lost");
      break;
    }
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - pen_up).count());
    const std::vector<std::uint8_t> undo = protocol::encode(protocol::Command{protocol::Command::Kind::undo, ""});
    if (::send(fd, undo.data(), undo.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(undo.size())) break;
    Clock::time_point ignored{};
    receive_until([](const protocol::Frame& f) { return std::holds_alternative<protocol::Overlay>(f); }, ignored);
  }
  ::close(fd);
  std::sort(ms.begin(), ms.end());
  state.counters["pen_up_to_overlay_median_ms"] = ms.empty() ? 0.0 : ms[ms.size() / 2];
}
BENCHMARK(BM_PenUpToContourOverlay)->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);

// Dragging the bean's hidden control point from a viewer (seed §3.8). `burst` = 1: one position
// sent -> its surface (mesh frame, then the overlay with the point there) received. `burst` = 20:
// 20 positions 5 ms apart (a 200 Hz pen) -> the surface of the last received, measured from the
// last one sent: coalescing keeps it near one update, however long the burst.
void BM_HandleDragToSurface(benchmark::State& state) {
  const core::Sketch bean = bundled_sketch("bean");
  const auto [dev, reports] = played(replay::synthesize_trace(bean, {}));
  BenchDaemon d("d", dev);
  if (!d.started) return state.SkipWithError("daemon did not start");
  BenchViewer viewer(connect_to(d.socket));
  d.src->push(reports);
  const auto is_mesh = [](const protocol::Frame& f) { return std::holds_alternative<protocol::MeshFrame>(f); };
  // The drawing is in the session once its overlay (with the hidden contours) is out.
  viewer.until([](const protocol::Frame& f) {
    const auto* ov = std::get_if<protocol::Overlay>(&f);
    return ov && ov->curves.size() > 1;
  });
  if (!viewer.send(protocol::Command{protocol::Command::Kind::complete, ""}) || !viewer.until(is_mesh))
    return state.SkipWithError("no surface");
  const core::ControlPointMove h = core::movable_control_points(core::complete_figure(bean).configurations[0]).at(2);
  const auto burst = static_cast<int>(state.range(0));
  std::vector<double> ms;
  int k = 0;
  for (auto _ : state) {
    Eigen::Vector2d last;
    Clock::time_point sent;
    for (int b = 0; b < burst; ++b, ++k) {
      if (b > 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      // Unique to each send: an overlay of an earlier one, still unread, is not taken for it.
      last = h.position + Eigen::Vector2d(1 + k % 6 + 0.01 * k, -(k % 4));
      sent = Clock::now();
      viewer.send(protocol::HandleDrag{static_cast<float>(h.position.x()), static_cast<float>(h.position.y()),
                                       static_cast<float>(last.x()), static_cast<float>(last.y()),
                                       protocol::HandleDrag::State::moving});
    }
    if (!viewer.until([&](const protocol::Frame& f) { return shows_handle_at(f, last); }))
      return state.SkipWithError("connection lost");
    const double t = std::chrono::duration<double>(Clock::now() - sent).count();
    state.SetIterationTime(t);
    ms.push_back(t * 1e3);
  }
  viewer.send(protocol::HandleDrag{0, 0, 0, 0, protocol::HandleDrag::State::cancelled});
  ::close(viewer.fd);
  std::sort(ms.begin(), ms.end());
  state.counters["drag_to_surface_median_ms"] = ms.empty() ? 0.0 : ms[ms.size() / 2];
}
BENCHMARK(BM_HandleDragToSurface)->Arg(1)->Arg(20)->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);

// Curves mode (seed ch. 5): pen-up -> the overlay with the new curve received by the viewer.
// Arg 0: a backbone of about 200 points (a 330 px stroke at the pen's 200 Hz, drawn in 1 s). Arg 1:
// its redraw after the viewer turned the view 60° (the seed's epipolar matching, the monotone one).
// An undo from the viewer takes the stroke back between iterations.
void BM_PenUpToCurveOverlay(benchmark::State& state) {
  const bool redraw = state.range(0) == 1;
  core::Sketch tail{{}, core::Mode::curves, {core::Stroke{}}};
  for (int k = 0; k <= 200; ++k)
    tail.strokes[0].points.push_back({530 + 330.0 * k / 200, 384 - 30 * std::sin(2 * M_PI * k / 200), 1, k / 200.0});
  tail.strokes[0].has_time = true;
  const auto [dev, reports] = played(replay::synthesize_trace(tail, {}));
  BenchDaemon d(redraw ? "r" : "b", dev, "curves");
  if (!d.started) return state.SkipWithError("daemon did not start");
  BenchViewer viewer(connect_to(d.socket));
  const auto is_status = [](const protocol::Frame& f) { return std::holds_alternative<protocol::StatusMessage>(f); };
  viewer.until(is_status);  // welcomed: the ink the pen sends from now on reaches this viewer
  if (redraw) {
    d.src->push(reports);
    if (!viewer.until([](const protocol::Frame& f) { return overlay_curve(f) != nullptr; }))
      return state.SkipWithError("no backbone");
    protocol::ViewCamera turned;
    const double c = std::cos(M_PI / 3), s = std::sin(M_PI / 3);
    turned.rotation = {
        1, 0, 0, 0, static_cast<float>(c), static_cast<float>(-s), 0, static_cast<float>(s), static_cast<float>(c)};
    viewer.send(turned);
    viewer.until([](const protocol::Frame& f) {
      const auto* st = std::get_if<protocol::StatusMessage>(&f);
      return st && st->text.find("redraw") != std::string::npos;
    });
  }
  std::vector<double> ms;
  for (auto _ : state) {
    d.src->push(reports);
    if (!viewer.until([](const protocol::Frame& f) {
          const auto* ink = std::get_if<protocol::Ink>(&f);
          return ink && ink->state == protocol::Ink::State::ended;
        }))
      return state.SkipWithError("connection lost");
    const Clock::time_point pen_up = d.src->last_before(Clock::now());
    if (!viewer.until([](const protocol::Frame& f) { return overlay_curve(f) != nullptr; }))
      return state.SkipWithError("connection lost");
    const double t = std::chrono::duration<double>(Clock::now() - pen_up).count();
    state.SetIterationTime(t);
    ms.push_back(t * 1e3);
    viewer.send(protocol::Command{protocol::Command::Kind::undo, ""});
    viewer.until([&](const protocol::Frame& f) {  // the undo's overlay: the backbone's lines, or nothing
      const auto* ov = std::get_if<protocol::Overlay>(&f);
      return ov && (redraw ? ov->curves.size() > 1 : ov->curves.empty());
    });
  }
  ::close(viewer.fd);
  std::sort(ms.begin(), ms.end());
  state.counters["pen_up_to_curve_overlay_median_ms"] = ms.empty() ? 0.0 : ms[ms.size() / 2];
}
BENCHMARK(BM_PenUpToCurveOverlay)->Arg(0)->Arg(1)->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);

}  // namespace
