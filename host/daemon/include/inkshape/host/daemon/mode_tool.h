#pragma once

#include <optional>
#include <string>

#include "inkshape/core/scene/session.h"
#include "inkshape/host/daemon/mesh_server.h"
#include "inkshape/host/pen/pen_gestures.h"
#include "inkshape/protocol/protocol.h"

namespace inkshape::host {

class ModeTool;

/// What the next_mode button and the viewer's `mode next` switch to: blobs, contour, curves, blobs.
core::Mode next_mode(core::Mode mode);

/// What a mode's tool may ask of the daemon: the session, its operations (logged, and what they
/// say shown), the status line, overlays and previews to the viewers, and the camera the user sees.
/// The daemon implements it; tests implement it without threads or sockets.
class ToolContext {
 public:
  virtual ~ToolContext() = default;
  /// The session the tools edit (a kiosk's reset replaces it: never keep a reference).
  virtual core::Session& session() = 0;
  /// Applies one operation; a refusal is logged and said, and gives nothing.
  virtual std::optional<core::OperationResult> apply(const core::Operation& op) = 0;
  /// The status line now.
  virtual void status(const std::string& text) = 0;
  /// The status line now, and kept in the one the work in hand ends with.
  virtual void say(const std::string& text) = 0;
  /// An overlay to the viewers, from `by` (the other tools then know theirs was replaced).
  virtual void publish_overlay(protocol::Overlay overlay, const ModeTool& by) = 0;
  /// A part's mesh as an edit in progress would leave it (the session is unchanged).
  virtual void publish_preview(core::PartId id, const core::Mesh& mesh) = 0;
  /// The camera the user sees: the viewer's since it last orbited, else the session's.
  virtual core::Camera camera() const = 0;
  /// Puts the viewer's camera in the session before an operation that reads the view.
  virtual void sync_view() = 0;
  /// The daemon's log.
  virtual void log(LogLevel level, const std::string& text) = 0;
};

/// One mode's handling of the pen (README, "Pen gestures"): a gesture in, the session's operations
/// and an overlay out. Each tool owns its mode's state, so a new mode or gesture touches one tool.
/// The base class does what every mode does alike: the eraser deletes the part under it, a barrel
/// drag moves the part it began on, and complete turns the selected curve into a cylinder or merges
/// the selected blob with its parent.
class ModeTool {
 public:
  explicit ModeTool(ToolContext& context) : context_(context) {}
  virtual ~ModeTool() = default;
  ModeTool(const ModeTool&) = delete;
  ModeTool& operator=(const ModeTool&) = delete;

  /// A pen gesture in this mode (Draw, Erase, Tap, DragMove, Drag, DragCancelled, Complete).
  virtual void gesture(const Gesture& g);
  /// The viewer's complete command (it retries what failed before).
  virtual void complete_command() { complete_part(); }
  /// This mode's overlay to the viewers, when it changed since it was last sent.
  virtual void publish_overlay() {}
  /// Another tool's overlay replaced this one's on the viewers: send it again next time.
  virtual void overlay_replaced() {}
  /// What the status line adds in this mode ("; next stroke: ...").
  virtual std::string status_suffix() const { return {}; }
  /// Undo or redo moved the scene: picks that may point at parts that went are forgotten.
  virtual void forget_picks() {}
  /// The session was replaced (a kiosk's idle reset): all of the mode's state goes.
  virtual void reset() {}

 protected:
  ToolContext& context() const { return context_; }
  core::Session& session() const { return context_.session(); }
  /// The eraser on a part deletes it (seed §4.4).
  void erase(const gesture::Erase& e);
  /// A barrel drag that began on a part moves it in the view plane.
  void translate(const gesture::Drag& d);
  /// The selected curve becomes a cylinder (seed §5.1.3), a selected blob merges with its parent
  /// (seed §4.4), one step per press.
  void complete_part();

 private:
  ToolContext& context_;
};

}  // namespace inkshape::host
