#pragma once

#include <optional>

#include "inkshape/core/scene/scene.h"
#include "inkshape/core/sketch/camera.h"
#include "inkshape/host/daemon/curve_pen.h"
#include "inkshape/host/daemon/overlay_labels.h"
#include "inkshape/protocol/protocol.h"

namespace inkshape::host {

/// Half the side of the section plane's square, world units.
inline constexpr double kSectionSquareHalf = 0.35;
/// The epipolar lines show once the view has turned this far (degrees) from the one the curve was
/// last drawn in; a redraw needs a view a redraw from is expected right from (kRedrawMaxExpectedError).
inline constexpr double kLinesMinDegrees = 1;

/// Curves mode's overlay in `camera` (seed §5.1.1-5.1.2, Figure 5.3): curve `id` as seen now
/// (label curve) and, once the view has turned kLinesMinDegrees from the one it was last drawn in,
/// each of its points' epipolar line clipped to the canvas (label epipolar_line): the lines its
/// redraw follows.
/// With a point picked for a section, the square of the plane normal to the curve there (label
/// section_plane, seed §5.1.2's gray square). With `moved`, the curve shows at those world points
/// instead (a drag's preview), over the lines it moves along. Empty when `id` is not a curve.
protocol::Overlay curve_overlay(const core::Scene& scene, core::PartId id, const core::Camera& camera,
                                const std::optional<CurvePoint>& section_at,
                                const std::vector<Eigen::Vector3d>* moved = nullptr);

}  // namespace inkshape::host
