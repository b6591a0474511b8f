#include "inkshape/host/daemon/pen_input.h"

#include <gtest/gtest.h>

#include "inkshape/core/io/sketch_json.h"
#include "inkshape/host/recordings/trace_pen_source.h"
#include "inkshape/replay/synth.h"

#include "test_data.h"

namespace inkshape::host {
namespace {

struct Seen {
  std::vector<Gesture> gestures;
  std::vector<protocol::Ink> ink;
  std::vector<std::string> log;
  int ended = 0;
};

PenInput pen_input(Recording trace, Seen& seen) {
  NormalizerConfig normalizer;
  normalizer.canvas = {1024, 768};
  auto quirks = load_quirks_dir(default_quirks_dir());
  EXPECT_TRUE(quirks);
  PenInput::Sinks sinks{[&](const Gesture& g) { seen.gestures.push_back(g); }, [&] { ++seen.ended; },
                        [&](protocol::Ink i) { seen.ink.push_back(std::move(i)); },
                        [&](LogLevel, const std::string& m) { seen.log.push_back(m); }};
  PlaybackOptions fast;
  fast.speed = 0;
  return PenInput(std::make_unique<TracePenSource>(std::move(trace), fast), quirks ? *quirks : std::vector<Quirk>{},
                  normalizer, GestureMapper(), std::move(sinks));
}

// The animal's seven strokes, replayed: seven drawings, their live ink numbered by stroke and each
// ended, then the end of the input; the pen's last report is recent.
TEST(PenInput, ATraceBecomesGesturesInkAndTheEndOfTheInput) {
  const core::Sketch sketch = core::parse_sketch_json(test::read_file("sketches/animal_blobs.json"));
  Seen seen;
  PenInput input = pen_input(replay::synthesize_trace(sketch), seen);
  const auto before = std::chrono::steady_clock::now();
  const std::atomic<bool> stop{false};
  input.run(stop);
  EXPECT_EQ(seen.ended, 1);
  ASSERT_EQ(seen.gestures.size(), sketch.strokes.size());
  for (const Gesture& g : seen.gestures) EXPECT_TRUE(std::holds_alternative<gesture::Draw>(g));
  std::uint32_t ended = 0;
  for (const protocol::Ink& i : seen.ink) {
    EXPECT_GE(i.stroke, 1u);
    EXPECT_LE(i.stroke, sketch.strokes.size());
    ended += i.state == protocol::Ink::State::ended;
  }
  EXPECT_EQ(ended, sketch.strokes.size());
  EXPECT_GE(input.last_pen(), before);
  EXPECT_EQ(seen.log.front(), "pen: inkshape reference pen tablet");
}

// A trace cut mid-stroke: that stroke is cancelled (the viewers' ink says so), no gesture comes of
// it, and the input still ends.
TEST(PenInput, ATraceThatStopsMidStrokeCancelsIt) {
  const core::Sketch sketch = core::parse_sketch_json(test::read_file("sketches/circle.json"));
  Recording trace = replay::synthesize_trace(sketch);
  trace.events.resize(trace.events.size() / 2);
  Seen seen;
  PenInput input = pen_input(std::move(trace), seen);
  const std::atomic<bool> stop{false};
  input.run(stop);
  EXPECT_EQ(seen.ended, 1);
  EXPECT_TRUE(seen.gestures.empty());
  ASSERT_FALSE(seen.ink.empty());
  EXPECT_EQ(seen.ink.back().state, protocol::Ink::State::cancelled);
}

}  // namespace
}  // namespace inkshape::host
