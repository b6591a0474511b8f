#pragma once

// A ToolContext without the daemon's threads and sockets: a real session, and a record of what a
// tool asked for (operations applied or refused, status lines, overlays, previews).
#include <string>
#include <utility>
#include <vector>

#include "inkshape/core/io/sketch_json.h"
#include "inkshape/host/daemon/mode_tool.h"

#include "test_data.h"

namespace inkshape::host::test {

class FakeToolContext final : public ToolContext {
 public:
  explicit FakeToolContext(core::Mode mode = core::Mode::blobs) {
    if (mode != core::Mode::blobs) session_.apply(core::op::ModeOp{mode});
  }
  core::Session& session() override { return session_; }
  std::optional<core::OperationResult> apply(const core::Operation& op) override {
    try {
      core::OperationResult r = session_.apply(op);
      applied.push_back(r.operation);
      say(r.message);
      return r;
    } catch (const std::exception& e) {
      refused.push_back(core::operation_name(op) + ": " + e.what());
      return std::nullopt;
    }
  }
  void status(const std::string& text) override { statuses.push_back(text); }
  void say(const std::string& text) override {
    if (!text.empty()) statuses.push_back(text);
  }
  void publish_overlay(protocol::Overlay overlay, const ModeTool& by) override {
    overlays.push_back(std::move(overlay));
    overlay_by.push_back(&by);
  }
  void publish_preview(core::PartId id, const core::Mesh& mesh) override { previews.push_back({id, mesh.triangles.size()}); }
  core::Camera camera() const override { return camera_.value_or(session_.camera()); }
  void sync_view() override {  // as the daemon does: the viewer's camera enters the session
    ++view_syncs;
    if (camera_ && *camera_ != session_.camera())
      apply(core::op::ViewOp{camera_->view.rotation, camera_->projection, camera_->eye_distance});
  }
  void log(LogLevel, const std::string& text) override { logs.push_back(text); }

  bool said(const std::string& part) const {
    for (const auto& s : statuses)
      if (s.find(part) != std::string::npos) return true;
    return false;
  }

  std::vector<std::string> applied, refused, statuses, logs;
  std::vector<protocol::Overlay> overlays;
  std::vector<const ModeTool*> overlay_by;
  std::vector<std::pair<core::PartId, std::size_t>> previews;  // part, triangles
  std::optional<core::Camera> camera_;
  int view_syncs = 0;

 private:
  core::Session session_{core::SessionOptions{}};
};

/// A bundled sketch's strokes (tests/data/sketches).
inline std::vector<core::Stroke> sketch_strokes(const std::string& name) {
  return core::parse_sketch_json(inkshape::test::read_file("sketches/" + name + ".json")).strokes;
}

/// Whether an overlay has a curve of `label` (docs/protocol.md, overlay).
inline bool has_label(const protocol::Overlay& o, std::uint8_t label) {
  for (const auto& c : o.curves)
    if (c.label == label) return true;
  return false;
}

}  // namespace inkshape::host::test
