#include "inkshape/host/daemon/scene_writer.h"

#include "inkshape/core/io/scene_export.h"
#include "inkshape/core/io/session_json.h"
#include "inkshape/util/text_file.h"

namespace inkshape::host {

SceneWriter::SceneWriter(SceneWriterOptions options) : options_(std::move(options)) {
  if (!options_.write_file) options_.write_file = util::write_file_atomic;
  if (!options_.on_error) options_.on_error = [](const std::string&) {};
  thread_ = std::thread([this] { run(); });
}

SceneWriter::~SceneWriter() {
  flush();
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void SceneWriter::submit(SceneSnapshot snapshot) {
  {
    std::lock_guard lock(mutex_);
    SceneSnapshot* last = pending_.empty() ? nullptr : &pending_.back();
    if (last && last->replaceable && snapshot.replaceable && last->dir == snapshot.dir &&
        last->session_name == snapshot.session_name) {
      *last = std::move(snapshot);
      ++replaced_;
    } else {
      pending_.push_back(std::move(snapshot));
    }
  }
  cv_.notify_all();
}

void SceneWriter::flush() {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [&] { return pending_.empty() && !busy_; });
}

std::size_t SceneWriter::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

std::size_t SceneWriter::replaced() const {
  std::lock_guard lock(mutex_);
  return replaced_;
}

void SceneWriter::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    cv_.wait(lock, [&] { return !pending_.empty() || stop_; });
    if (pending_.empty()) return;  // stopping with nothing left
    SceneSnapshot s = std::move(pending_.front());
    pending_.pop_front();
    busy_ = true;
    lock.unlock();
    write(s);
    lock.lock();
    busy_ = false;
    ++written_;
    cv_.notify_all();
  }
}

void SceneWriter::write(const SceneSnapshot& s) {
  const std::string session_doc = core::to_session_json(s.canvas, s.log);
  if (auto r = options_.write_file(s.dir + "/" + s.session_name, session_doc + "\n"); !r)
    options_.on_error(r.error().message);
  if (s.scene.size() == 0) return;
  for (const std::string& name : s.mesh_names) {
    const std::string path = s.dir + "/" + name;
    try {
      if (auto r = options_.write_file(path, core::export_scene(s.scene, core::mesh_format_for(path))); !r)
        options_.on_error(r.error().message);
    } catch (const std::exception& e) {
      options_.on_error(path + ": export failed: " + e.what());
    }
  }
}

}  // namespace inkshape::host
