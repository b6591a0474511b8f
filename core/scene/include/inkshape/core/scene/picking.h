#pragma once

#include "inkshape/core/scene/scene.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

/// The part seen at a canvas point (the front-most one whose projection covers it), or kNoPart:
/// what a barrel-button click selects and what the eraser touches.
PartId part_at(const Scene& scene, const View& view, double x_px, double y_px);

}  // namespace inkshape::core
