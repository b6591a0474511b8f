#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "inkshape/host/daemon/mesh_server.h"
#include "inkshape/host/pen/pen_gestures.h"
#include "inkshape/host/pen/pen_pipeline.h"
#include "inkshape/host/pen/pen_source.h"

namespace inkshape::host {

/// The daemon's pen path, on its own thread: a source's reports through one pipeline per device
/// into strokes, the live ink to the viewers, and gestures out. It never waits for the modeller, a
/// viewer or the disk; a device that cannot be decoded is logged and ignored, one that is lost
/// cancels its stroke.
class PenInput {
 public:
  struct Sinks {
    std::function<void(Gesture)> gesture;
    std::function<void()> input_ended;
    std::function<void(protocol::Ink)> ink;
    LogSink log;
  };
  /// One pipeline per device of `source` (more as tablets are plugged in); what comes out goes to `sinks`.
  PenInput(std::unique_ptr<PenSource> source, std::vector<Quirk> quirks, NormalizerConfig normalizer,
           GestureMapper gestures, Sinks sinks);
  /// Reads until `stop` or the end of the input.
  void run(const std::atomic<bool>& stop);
  /// When the pen last sent a report (steady clock).
  std::chrono::steady_clock::time_point last_pen() const;

 private:
  void open_pipelines();
  void end_of_stream(std::vector<StrokeEvent>& events);
  void read(const ReadResult& r, std::vector<StrokeEvent>& events);
  void publish(const StrokeEvent& e);

  std::unique_ptr<PenSource> source_;
  std::vector<Quirk> quirks_;
  NormalizerConfig normalizer_;
  GestureMapper gestures_;
  Sinks sinks_;
  std::vector<std::optional<PenPipeline>> pipelines_;
  std::uint32_t stroke_id_ = 0;
  std::atomic<std::chrono::steady_clock::rep> last_pen_{std::chrono::steady_clock::now().time_since_epoch().count()};
};

}  // namespace inkshape::host
