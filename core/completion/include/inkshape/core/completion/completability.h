#pragma once

#include "inkshape/core/completion/contour_junctions.h"

namespace inkshape::core {

struct CompletabilityOptions {
  double probe_px = 3.0;  // how far beside a contour its sides are probed
};

/// Rejects drawings that no good surface can produce (seed §3.4.6, Figure 3.2) before any search:
/// throws UncompletableDrawing naming the reason and the place for an open segment (a stroke in the
/// outer region that meets no other contour; inside an outline it is fine: a torus seen nearly
/// edge-on shows one as its inner contour, Figure 3.22's cusp-cusp case); a cusp or a tee whose hidden continuation
/// would lie in the outer region (which has no sheets, so no hidden contour fits there); a contour
/// with the outer region on its surface side (a clockwise outermost contour); a tee whose stroke
/// arrives from the surface side of the contour it ends on (the visible part of an occluded contour
/// lies on the occluder's right, docs/contour_labels.md §2.3). The outer region is found by a
/// flood fill of the visible contours rasterized at one pixel (tees joined to the contour they touch).
void check_completable(const ContourJunctions& junctions, const CompletabilityOptions& options = {});

}  // namespace inkshape::core
