#pragma once

#include <string>
#include <vector>

#include "inkshape/core/completion/labeled_drawing.h"

namespace inkshape::core {

/// Checks a labeled drawing against Huffman's rules for smooth objects (seed Figure 3.1;
/// docs/contour_labels.md §2), independently of how it was made: visible edges 0 and hidden ones
/// >= 1; every cusp joins a branch to the next with labels differing by 1, the leaving branch on
/// the left of the arriving one; at every T the occluding contour keeps its label a and the
/// occluded one has b on its right and b + 2 on its left with a <= b; every region has 2 w >= 0
/// sheets (w its winding number) and every edge's label is at most the sheets on its right; every
/// closed contour has an even number of cusps. Returns what is violated, empty when the drawing
/// is consistent.
std::vector<std::string> huffman_violations(const LabeledDrawing& drawing);

/// The number of surface sheets over point p: twice the winding number of the drawing's oriented
/// contours around p (docs/contour_labels.md §1.2), counter-clockwise as the user sees it being positive.
int sheets_at(const LabeledDrawing& drawing, const Eigen::Vector2d& p);

}  // namespace inkshape::core
