#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "inkshape/host/pen/canvas_mapping.h"
#include "inkshape/host/daemon/mesh_server.h"
#include "inkshape/host/pen/pen_source.h"
#include "inkshape/host/pen/pressure_curve.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

struct DaemonOptions {
  std::string socket;      // Unix socket viewers connect to
  std::string export_dir;  // empty: no export
  std::string canvas = "1024x768";
  std::string quirks_dir;                                  // empty: the bundled quirks
  std::string barrel = "drag", secondary_barrel = "undo";  // pen gestures (README)
  bool once = false;                                       // finish when the input ends
  std::optional<TabletArea> active_area;                   // part of the tablet used (its units, mm when known)
  PressureCurve pressure_curve;                            // Bezier control points (linear by default)
  /// Kiosks: after this many seconds without the pen the session is archived (a timestamped
  /// session and scene in the export folder) and the scene cleared; 0 never.
  double idle_reset_s = 0;
  std::size_t archive_keep = 20;  // archived sessions kept; older ones are deleted
  std::string mode = "blobs";     // the mode a session starts in: blobs, contour or curves
  /// Contour mode: the drawing in progress is completed into a surface once the pen has been out of
  /// proximity this many seconds (and when the input ends); 0: only by a `complete` button.
  double complete_after_s = 1.5;
  /// Blobs: the stroke's mean pressure sets the blob's depth (docs/implicit_surfaces.md §6).
  bool pressure_depth = false;
};

/// The live-sketching engine of inkshaped, without its command line and signals: a pen source in,
/// a modelling session, meshes out to viewers and an export folder. Threads: input (the pen path:
/// decode, strokes, live ink; it never waits for the modeller, a viewer or the disk), model (the
/// session), and the mesh server's. A kiosk or a test can run it in-process.
class Daemon {
 public:
  Daemon(DaemonOptions options, LogSink log);
  ~Daemon();  // shuts down
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;

  /// Builds the pipelines for the source's devices, starts serving and the threads.
  Expected<void> start(std::unique_ptr<PenSource> source);
  /// With `once`: the input ended and its last stroke is modelled and published.
  bool finished() const;
  /// Stops input and model, writes the last scene, flushes viewers, removes the socket.
  void shutdown();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inkshape::host
