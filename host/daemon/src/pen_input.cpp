#include "inkshape/host/daemon/pen_input.h"

namespace inkshape::host {

using Clock = std::chrono::steady_clock;

PenInput::PenInput(std::unique_ptr<PenSource> source, std::vector<Quirk> quirks, NormalizerConfig normalizer,
                   GestureMapper gestures, Sinks sinks)
    : source_(std::move(source)),
      quirks_(std::move(quirks)),
      normalizer_(std::move(normalizer)),
      gestures_(std::move(gestures)),
      sinks_(std::move(sinks)) {
  open_pipelines();
}

Clock::time_point PenInput::last_pen() const { return Clock::time_point(Clock::duration(last_pen_.load())); }

// Pipelines for the source's devices that have none yet (at start, and as tablets are plugged in).
void PenInput::open_pipelines() {
  for (std::size_t i = pipelines_.size(); i < source_->devices().size(); ++i) {
    const DeviceInfo& d = source_->devices()[i];
    auto p = PenPipeline::create(d, quirks_, normalizer_);
    if (!p) {
      sinks_.log(LogLevel::warning, "device \"" + d.name + "\" ignored: " + p.error().message);
      pipelines_.emplace_back();
      continue;
    }
    sinks_.log(LogLevel::info, "pen: " + d.name);
    pipelines_.emplace_back(std::move(*p));
  }
}

void PenInput::run(const std::atomic<bool>& stop) {
  std::vector<StrokeEvent> events;
  std::vector<Gesture> gestures;
  while (!stop) {
    const ReadResult r = source_->read(100);
    events.clear();
    if (r.status == ReadResult::Kind::end_of_stream) return end_of_stream(events);
    read(r, events);
    for (const StrokeEvent& e : events) {
      publish(e);
      gestures.clear();
      gestures_.feed(e, gestures);
      for (auto& g : gestures) sinks_.gesture(std::move(g));
    }
  }
}

// A trace that stops mid-stroke is a device lost mid-stroke: the stroke is cancelled.
void PenInput::end_of_stream(std::vector<StrokeEvent>& events) {
  for (auto& p : pipelines_)
    if (p) p->device_lost(events);
  for (const StrokeEvent& e : events)
    if (e.type == StrokeEvent::Type::cancelled) {
      sinks_.log(LogLevel::info, "stroke cancelled: the input ended mid-stroke");
      sinks_.ink(protocol::Ink{stroke_id_, protocol::Ink::State::cancelled, {}});
    }
  sinks_.log(LogLevel::info, "input ended");
  sinks_.input_ended();
}

void PenInput::read(const ReadResult& r, std::vector<StrokeEvent>& events) {
  if (r.status == ReadResult::Kind::device_lost) {
    sinks_.log(LogLevel::warning, "device lost: " + r.message);
    if (r.device < pipelines_.size() && pipelines_[r.device]) pipelines_[r.device]->device_lost(events);
  } else if (r.status == ReadResult::Kind::device_added) {
    if (source_->devices().size() > pipelines_.size()) {
      sinks_.log(LogLevel::info, "tablet connected: " + r.message);
      open_pipelines();  // the new devices
    } else {
      sinks_.log(LogLevel::info, "device back: " + r.message);
    }
  } else if (r.status == ReadResult::Kind::report) {
    last_pen_ = Clock::now().time_since_epoch().count();
    if (r.report.device >= pipelines_.size() || !pipelines_[r.report.device]) return;
    if (auto s = pipelines_[r.report.device]->feed(r.report.bytes, r.report.t, events); !s)
      sinks_.log(LogLevel::debug, "report ignored: " + s.error().message);
  }
}

// The live ink: points while the stroke is drawn, then how it ended.
void PenInput::publish(const StrokeEvent& e) {
  using T = StrokeEvent::Type;
  if (e.type == T::began) ++stroke_id_;
  if (e.type == T::began || e.type == T::moved) {
    protocol::Ink ink{stroke_id_, protocol::Ink::State::drawing, {}};
    ink.points.push_back(
        {static_cast<float>(e.point.x), static_cast<float>(e.point.y), static_cast<float>(e.point.pressure)});
    sinks_.ink(std::move(ink));
  } else if (e.type == T::ended || e.type == T::cancelled) {
    sinks_.ink(protocol::Ink{stroke_id_, e.type == T::ended ? protocol::Ink::State::ended : protocol::Ink::State::cancelled, {}});
    if (e.type == T::cancelled) sinks_.log(LogLevel::info, "stroke cancelled (pen left or device lost)");
  }
}

}  // namespace inkshape::host
