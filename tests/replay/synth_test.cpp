#include "inkshape/replay/synth.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "inkshape/core/io/sketch_json.h"
#include "inkshape/core/sketch/errors.h"
#include "inkshape/host/pen/pen_pipeline.h"
#include "inkshape/replay/trace_decode.h"

#include "test_data.h"

namespace inkshape::replay {
namespace {

struct Nearest {
  double distance;
  double pressure;  // drawn pressure interpolated at the nearest point
};

// The nearest point of the drawn path to (x, y), searched forward from segment `cursor` (decoded
// points come in drawing order, and closed strokes end where they began).
Nearest nearest_on(const core::Stroke& s, double x, double y, std::size_t& cursor) {
  Nearest best{1e18, 0};
  std::size_t best_i = cursor;
  for (std::size_t i = cursor; i + 1 < s.points.size() && i < cursor + 64; ++i) {
    const auto& a = s.points[i];
    const auto& b = s.points[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    const double t = l2 > 0 ? std::clamp(((x - a.x) * dx + (y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
    const double d = std::hypot(a.x + t * dx - x, a.y + t * dy - y);
    if (d < best.distance) {
      best = {d, a.pressure + t * (b.pressure - a.pressure)};
      best_i = i;
    }
  }
  cursor = best_i;
  return best;
}

TraceDecode through_text(const core::Sketch& sk) {
  const host::Recording rec = synthesize_trace(sk);
  auto parsed = host::parse_hid_recording(host::write_hid_recording(rec));
  EXPECT_TRUE(parsed);
  DecodeOptions o;
  o.normalizer.canvas = sk.canvas;
  return decode_trace(*parsed, o);
}

// synth -> trace text -> the whole host pipeline gives back what was drawn.
TEST(Synth, RoundTripOfEveryBundledSketch) {
  for (const std::string& f : test::files_in("sketches", ".json")) {
    core::Sketch sk = core::parse_sketch_json(test::read_file("sketches/" + f));
    for (core::Stroke& s : sk.strokes) {
      s.has_pressure = true;
      for (std::size_t i = 0; i < s.points.size(); ++i)
        s.points[i].pressure = 0.2 + 0.6 * static_cast<double>(i) / static_cast<double>(s.points.size());
    }
    const TraceDecode td = through_text(sk);
    ASSERT_EQ(td.sketch.strokes.size(), sk.strokes.size()) << f;
    for (std::size_t k = 0; k < sk.strokes.size(); ++k) {
      const core::Stroke& drawn = sk.strokes[k];
      const core::Stroke& got = td.sketch.strokes[k];
      ASSERT_GE(got.points.size(), 2u) << f;
      std::size_t cursor = 0;
      for (const core::StrokePoint& p : got.points) {
        const Nearest n = nearest_on(drawn, p.x, p.y, cursor);
        EXPECT_LT(n.distance, 0.5) << f << " stroke " << k;
        EXPECT_NEAR(p.pressure, n.pressure, 1.0 / 4096) << f << " stroke " << k;
      }
      EXPECT_LT(
          std::hypot(got.points.front().x - drawn.points.front().x, got.points.front().y - drawn.points.front().y), 0.5)
          << f;
      EXPECT_LT(std::hypot(got.points.back().x - drawn.points.back().x, got.points.back().y - drawn.points.back().y),
                0.5)
          << f;
      for (std::size_t i = 1; i < got.points.size(); ++i) EXPECT_GE(got.points[i].t, got.points[i - 1].t);
    }
  }
}

TEST(Synth, DefaultPressureWhenTheSketchHasNone) {
  const core::Sketch sk = core::parse_sketch_json(test::read_file("sketches/circle.json"));
  ASSERT_FALSE(sk.strokes[0].has_pressure);
  const TraceDecode td = through_text(sk);
  ASSERT_EQ(td.sketch.strokes.size(), 1u);
  for (const auto& p : td.sketch.strokes[0].points) {
    EXPECT_GE(p.pressure, default_pressure(0.0) - 1.0 / 4096);
    EXPECT_LE(p.pressure, default_pressure(0.5) + 1.0 / 4096);
  }
}

TEST(Synth, EraserStrokesStayEraser) {
  core::Sketch sk;
  core::Stroke s;
  s.tool = core::Tool::eraser;
  s.points = {{100, 100, 1, 0}, {200, 150, 1, 0}};
  sk.strokes = {s};
  const TraceDecode td = through_text(sk);
  ASSERT_EQ(td.sketch.strokes.size(), 1u);
  EXPECT_EQ(td.sketch.strokes[0].tool, core::Tool::eraser);
}

// A barrel stroke holds the button from the hover approach to the lift: the stroke events see it
// pressed before the tip goes down and released after it lifts; the other strokes never see it.
TEST(Synth, BarrelStrokesHoldTheButtonAroundTheStroke) {
  core::Sketch sk;
  sk.strokes = {core::Stroke{{{100, 100}, {200, 150}}}, core::Stroke{{{300, 300}, {360, 320}}}};
  SynthOptions so;
  so.barrel_strokes = {1};
  const host::Recording rec = synthesize_trace(sk, so);
  host::NormalizerConfig n;
  n.canvas = sk.canvas;
  auto pipeline = host::PenPipeline::create(host::recorded_device_info(rec, 0), {}, n);
  ASSERT_TRUE(pipeline);
  std::vector<host::StrokeEvent> events;
  for (const host::RecordedEvent& e : rec.events)
    ASSERT_TRUE(pipeline->feed(e.bytes, static_cast<double>(e.time_us) * 1e-6, events));
  std::string order;  // b/e stroke began/ended, P/R barrel pressed/released
  using T = host::StrokeEvent::Type;
  for (const host::StrokeEvent& e : events) {
    if (e.type == T::began) order += 'b';
    if (e.type == T::ended) order += 'e';
    if ((e.type == T::button_pressed || e.type == T::button_released) && e.button == host::PenButton::barrel)
      order += e.type == T::button_pressed ? 'P' : 'R';
  }
  EXPECT_EQ(order, "bePbeR");
  so.barrel_strokes = {2};
  EXPECT_THROW(synthesize_trace(sk, so), core::InvalidInput);
}

TEST(Synth, EmptyStrokeIsInvalid) {
  core::Sketch sk;
  sk.strokes.resize(1);
  EXPECT_THROW(synthesize_trace(sk), core::InvalidInput);
}

}  // namespace
}  // namespace inkshape::replay
