#pragma once

// Labeled drawings for the contour-surface tests: the corpus's, completed, and the oracle's.
#include <string>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/contour/paneling.h"
#include "inkshape/core/contour/panels.h"
#include "inkshape/core/contour/planar_triangulation.h"

#include "blob_fixtures.h"
#include "visible_contours.h"

namespace inkshape::core::test_fixtures {

inline LabeledDrawing labeled(const Sketch& s) { return complete_figure(s).configurations.at(0).drawing; }
inline LabeledDrawing labeled(const std::string& name) { return labeled(sketch(name)); }

/// The torus tilted until its hole shows two tees and two cusps (docs/contour_labels.md §1.8).
inline LabeledDrawing tilted_torus() {
  using namespace test_oracle;
  return labeled(visible_contours({transformed(torus(1.5, 0.55), rotation_x(66), {0, 0, 0})}).sketch);
}

/// Every stage up to the paneling, kept together.
struct Paneled {
  LabeledDrawing drawing;
  PlanarTriangulation triangulation;
  Panels panels;
  Paneling paneling;
};
inline Paneled paneled(LabeledDrawing d) {
  Paneled p{std::move(d), {}, {}, {}};
  p.triangulation = triangulate_drawing(p.drawing);
  p.panels = find_panels(p.drawing, p.triangulation);
  p.paneling = build_paneling(p.drawing, p.triangulation, p.panels);
  return p;
}

}  // namespace inkshape::core::test_fixtures
