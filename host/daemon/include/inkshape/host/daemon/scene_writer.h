#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "inkshape/core/scene/scene.h"
#include "inkshape/core/scene/session.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

/// What one write puts on disk: the scene (as meshes) and the session that made it (as
/// `session/1`), under the given file names in `dir`. Cheap to make: the scene's parts share
/// their shapes with the session's (docs/architecture.md, "Undo").
struct SceneSnapshot {
  std::string dir;
  core::Scene scene;
  core::Canvas canvas;
  std::vector<core::Operation> log;
  std::string session_name = "session.json";
  std::vector<std::string> mesh_names = {"scene.glb", "scene.obj"};
  /// A later snapshot of the same files replaces this one while it waits. False for archives,
  /// which are written whatever follows them.
  bool replaceable = true;
};

struct SceneWriterOptions {
  /// How a file is written (atomically by default); tests slow it down.
  std::function<Expected<void>(const std::string& path, std::string_view data)> write_file;
  /// Where errors go (a full disk, a missing folder): the writer goes on with the next snapshot.
  std::function<void(const std::string&)> on_error;
};

/// Writes scene snapshots on a thread of its own, coalesced: at most one write in flight and one
/// pending per set of files, a newer snapshot replacing the pending one (archives are never
/// replaced). A burst of strokes on a slow disk never queues files, and the modeller never waits
/// for the disk.
class SceneWriter {
 public:
  explicit SceneWriter(SceneWriterOptions options = {});
  ~SceneWriter();  // writes what is pending, then stops
  SceneWriter(const SceneWriter&) = delete;
  SceneWriter& operator=(const SceneWriter&) = delete;

  /// Hands a snapshot over; it replaces a pending, replaceable one of the same files.
  void submit(SceneSnapshot snapshot);
  /// Waits until nothing is in flight or pending.
  void flush();

  /// Snapshots written, and snapshots dropped because a newer one replaced them.
  std::size_t written() const;
  std::size_t replaced() const;

 private:
  void run();
  void write(const SceneSnapshot& s);

  SceneWriterOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<SceneSnapshot> pending_;
  bool busy_ = false, stop_ = false;
  std::size_t written_ = 0, replaced_ = 0;
  std::thread thread_;  // last: starts once the rest is ready
};

}  // namespace inkshape::host
