#pragma once

#include <vector>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/sketch/stroke.h"
#include "inkshape/host/daemon/overlay_labels.h"
#include "inkshape/protocol/protocol.h"

namespace inkshape::host {

/// Contour mode's drawing in progress (seed §3.4): the visible contours drawn and, when the
/// drawing completes, the best configuration's hidden contours (labels 1 and 2, their Huffman
/// labels) and hidden cusps.
protocol::Overlay drawing_overlay(const std::vector<core::Stroke>& drawn, const core::LabeledDrawing* completed);

/// A contour surface's configuration for editing (seed §3.8): its hidden contours and hidden
/// cusps, and a handle around each control point a user may move (movable_control_points).
protocol::Overlay handles_overlay(const core::CompletionConfiguration& configuration);

/// Half the side of a handle's square, canvas px; a drag that begins this near a control point
/// (or a little nearer than the square's corner) takes it.
inline constexpr double kHandleRadius = 4;

}  // namespace inkshape::host
