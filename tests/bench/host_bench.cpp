#include <cmath>

#include <benchmark/benchmark.h>

#include "inkshape/core/sketch/sketch.h"
#include "inkshape/host/pen/pen_pipeline.h"
#include "inkshape/host/recordings/recording.h"
#include "inkshape/replay/synth.h"

namespace {

using namespace inkshape;

host::Recording synthetic_trace() {
  core::Sketch sk;
  for (int s = 0; s < 20; ++s) {
    core::Stroke st;
    for (int i = 0; i < 400; ++i)
      st.points.push_back({100.0 + 300 * std::cos(i * 0.0157) + s, 300.0 + 200 * std::sin(i * 0.0157), 1, 0});
    sk.strokes.push_back(st);
  }
  return replay::synthesize_trace(sk);
}

// Decode + normalize + stroke building, per report.
void BM_PenPipeline(benchmark::State& state) {
  const host::Recording rec = synthetic_trace();
  host::DeviceInfo d;
  d.report_descriptor = rec.devices[0].descriptor;
  auto pipe = host::PenPipeline::create(d, {}, {});
  std::vector<host::StrokeEvent> events;
  events.reserve(64);
  std::size_t n = 0;
  for (auto _ : state) {
    for (const auto& e : rec.events) {
      (void)pipe->feed(e.bytes, static_cast<double>(e.time_us) * 1e-6, events);
      events.clear();
    }
    n += rec.events.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
}
BENCHMARK(BM_PenPipeline);

void BM_HidRecorderParse(benchmark::State& state) {
  const std::string text = host::write_hid_recording(synthetic_trace());
  for (auto _ : state) {
    auto r = host::parse_hid_recording(text);
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_HidRecorderParse);

}  // namespace

