#pragma once

#include <optional>

#include <Eigen/Core>

#include "inkshape/host/daemon/curve_pen.h"
#include "inkshape/host/daemon/mode_tool.h"

namespace inkshape::host {

/// Curves mode (seed ch. 5, docs/curves.md §7): a tip stroke is what the status line's "next stroke"
/// says (a new curve, a redraw along the epipolar lines once the view has turned, or a section after
/// a tap picked its point); a barrel drag begun on a curve shears it or moves an end, shown as the
/// pen moves; the overlay shows the selected curve, its epipolar lines and the section's square.
class CurveTool final : public ModeTool {
 public:
  using ModeTool::ModeTool;
  /// A drawn stroke (curve, redraw or section), a tap (the section's point), a barrel drag on a
  /// curve (previewed, then one edit); everything else as in every mode.
  void gesture(const Gesture& g) override;
  /// The selected curve, its epipolar lines once the view turns, the square a section is drawn on.
  void publish_overlay() override;
  /// Another overlay replaced this one: send it again next time.
  void overlay_replaced() override { overlay_.reset(); }
  /// "; next stroke: ..." in the view the user sees.
  std::string status_suffix() const override;
  /// The tapped section point may be gone after an undo or redo.
  void forget_picks() override { section_at_.reset(); }
  /// A new session: no tap, no drag.
  void reset() override;

 private:
  NextCurveStroke next_curve() const;
  std::optional<CurvePoint> curve_at(const Eigen::Vector2d& at) const;
  void draw(const core::Stroke& stroke);
  void pick_section_point(const Eigen::Vector2d& at);
  bool drag_curve(const Eigen::Vector2d& from, const Eigen::Vector2d& to);
  void preview_drag(const Eigen::Vector2d& from, const Eigen::Vector2d& to);
  void end_drag();

  std::optional<CurvePoint> section_at_;  // a tap picked it for a section
  struct Drag {
    std::optional<CurvePoint> point;  // the curve point it began on, if any
  };
  std::optional<Drag> drag_;                  // a barrel drag in progress
  std::optional<protocol::Overlay> overlay_;  // the overlay last sent
};

}  // namespace inkshape::host
