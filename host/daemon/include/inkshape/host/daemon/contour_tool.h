#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/scene/control_point_drag.h"
#include "inkshape/host/daemon/mode_tool.h"
#include "inkshape/protocol/protocol.h"

namespace inkshape::host {

/// Contour mode (seed ch. 3): tip strokes are the visible contours of the drawing in progress,
/// completed into a surface by the complete button, when the pen has been away long enough, or when
/// the input ends; the overlay shows the drawing with its best completion, or the selected surface's
/// hidden contours and the handles of their control points, which a barrel drag (or the viewer's
/// handle_drag) moves with Rules 1-5 checked as it goes (seed §3.8). The handles are shown and
/// dragged in blobs mode too, so the daemon asks this tool for them whatever the mode.
class ContourTool final : public ModeTool {
 public:
  enum class DragPhase { moving, released, cancelled };

  using ModeTool::ModeTool;
  /// A drawn contour, a barrel drag on a handle (previewed, then one move), complete; everything
  /// else as in every mode.
  void gesture(const Gesture& g) override;
  /// Completes the drawing in progress, even one that failed before.
  void complete_command() override;
  /// The drawing in progress with its best completion, or the selected surface's handles.
  void publish_overlay() override;
  /// Another overlay replaced this one: send it again next time.
  void overlay_replaced() override { overlay_stale_ = true; }

  /// Builds the drawing in progress, once per drawing (one that cannot be completed says why and
  /// waits for more strokes).
  void complete_drawing();
  /// Completes the drawing when the pen has been away `away` and that is at least `after`; true
  /// when the session changed.
  bool complete_if_pen_away(std::chrono::duration<double> away, double after_s);
  /// The viewer's choose_alternative command: "next" cycles, a number (1 the best) picks, on the
  /// selected contour surface (seed §3.8).
  void choose_alternative(const std::string& argument);
  /// A drag from the viewer or the pen that began at `from`: when it began on a handle of the
  /// edited surface, its control point follows to `to`. False when the drag is not a handle's.
  bool drag_handle(const Eigen::Vector2d& from, const Eigen::Vector2d& to, DragPhase phase);
  /// The viewer's handle_drag (protocol version 3): its positions arrive coalesced.
  void viewer_drag(const protocol::HandleDrag& d);
  /// A handle is being dragged: the viewers see its previews, the session is unchanged.
  bool dragging() const { return drag_.has_value(); }
  /// The drag ends: released, it becomes one MoveControlPoint (one undo takes it back); cancelled,
  /// the part shows as it was.
  void end_drag(bool commit);

 private:
  const core::ContourPayload* edited_surface() const;
  bool begin_drag(const Eigen::Vector2d& at);
  void preview_drag(const Eigen::Vector2d& to);
  protocol::Overlay drawing_in_progress_overlay(const std::vector<core::Stroke>& drawn) const;
  std::vector<core::Stroke> cleaned(const std::vector<core::Stroke>& strokes) const;
  core::FiguralCompletion completed(const std::vector<core::Stroke>& strokes) const;

  std::size_t completion_tried_ = static_cast<std::size_t>(-1);  // the session log's size at the last try
  std::vector<core::Stroke> overlay_of_;                         // the drawing the last overlay showed
  std::shared_ptr<const core::FiguralCompletion> drawing_completion_;  // the last contour stroke's completion
  std::vector<core::Stroke> drawing_of_;                               // ... of this drawing
  const void* overlay_shape_ = nullptr;                  // the contour surface whose handles it showed
  bool overlay_stale_ = false;                           // another overlay is showing: send this one again
  std::optional<core::ControlPointDrag> drag_;           // a handle being dragged (seed §3.8)
  Eigen::Vector2d drag_tried_ = Eigen::Vector2d::Zero();  // ... the last position it was shown at
  std::optional<Eigen::Vector2d> no_handle_at_;           // a drag that began here is not a handle's
};

}  // namespace inkshape::host
