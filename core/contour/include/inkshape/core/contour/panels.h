#pragma once

#include <vector>

#include "inkshape/core/completion/labeled_drawing.h"
#include "inkshape/core/contour/planar_triangulation.h"

namespace inkshape::core {

/// Half-edge h of drawing edge h / 2: even h runs along the edge (its face is the edge's left),
/// odd h against it (its face is the edge's right).
inline int half_edge(int edge, bool along) { return 2 * edge + (along ? 0 : 1); }

/// A 2D panel (seed §3.5.1): a bounded face of the drawing, its outer cycle counter-clockwise and
/// its holes clockwise, each a cycle of half-edges with the panel on their left.
struct Panel {
  std::vector<int> boundary;
  std::vector<std::vector<int>> holes;
  int sheets = 0;   // 2 w, w the winding number of the drawing around it (docs/contour_labels.md §1.2)
  double area = 0;  // of the outer cycle, in square pixels
};

struct Panels {
  std::vector<Panel> panels;
  std::vector<int> left, right;  // per drawing edge: the panel on its left and on its right; -1 outside
};

/// The panels of a labeled drawing (seed §3.5.1): every face cycle found by the leftmost outgoing
/// edge rule (the seed's Figure 3.24, with angles taken from the triangulation's own contour edges
/// so that tangent branches at a cusp are told apart exactly), counter-clockwise cycles as panels,
/// clockwise ones as holes of the smallest panel containing them or as the outer face's boundary;
/// then the sheets of every panel from n(left) = n(right) + 2 across every edge. Throws
/// InvalidInput when the labels disagree with the sheets (docs/contour_labels.md §1.2).
Panels find_panels(const LabeledDrawing& drawing, const PlanarTriangulation& triangulation);

}  // namespace inkshape::core
