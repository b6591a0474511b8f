#include "inkshape/core/contour/panels.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

#include "contour_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

std::vector<int> sheet_counts(const Panels& p) {
  std::vector<int> n;
  for (const Panel& panel : p.panels) n.push_back(panel.sheets);
  std::sort(n.begin(), n.end());
  return n;
}

// docs/contour_labels.md §1.7: the body P has 2 sheets and the lobe Q behind the cusp 4.
TEST(Panels, TheBeanHasABodyAndALobe) {
  const LabeledDrawing d = labeled("bean");
  const Panels p = find_panels(d, triangulate_drawing(d));
  EXPECT_EQ(sheet_counts(p), (std::vector<int>{2, 4}));
  for (std::size_t e = 0; e < d.edges.size(); ++e) EXPECT_GE(p.left[e], 0);  // the surface side is a panel
}

// Seen from above, the torus is an annulus (2 sheets) with the hole as a hole of it, and the hole
// a panel of its own with no sheets; tilted, the lobes at its cusps have 4 (§1.8).
TEST(Panels, TheTorusHasItsHoleAsAHole) {
  const LabeledDrawing top = labeled("torus");
  const Panels p = find_panels(top, triangulate_drawing(top));
  EXPECT_EQ(sheet_counts(p), (std::vector<int>{0, 2}));
  const auto annulus = std::find_if(p.panels.begin(), p.panels.end(), [](const Panel& q) { return q.sheets == 2; });
  EXPECT_EQ(annulus->holes.size(), 1u);
  const LabeledDrawing tilted = tilted_torus();
  EXPECT_EQ(sheet_counts(find_panels(tilted, triangulate_drawing(tilted))), (std::vector<int>{0, 2, 4, 4}));
}

TEST(Panels, EveryHalfEdgeIsOnExactlyOneCycle) {
  const LabeledDrawing d = tilted_torus();
  const Panels p = find_panels(d, triangulate_drawing(d));
  std::vector<int> seen(2 * d.edges.size(), 0);
  for (const Panel& panel : p.panels) {
    for (int h : panel.boundary) ++seen[h];
    for (const auto& hole : panel.holes)
      for (int h : hole) ++seen[h];
  }
  // Half-edges of the outer face's boundary are on no panel; all others on one.
  for (std::size_t h = 0; h < seen.size(); ++h) EXPECT_LE(seen[h], 1);
  for (std::size_t e = 0; e < d.edges.size(); ++e) EXPECT_EQ(seen[half_edge(static_cast<int>(e), true)], 1);
}

TEST(Panels, ALabelThatDisagreesWithTheSheetsIsRefused) {
  LabeledDrawing d = labeled("bean");
  for (DrawingEdge& e : d.edges)
    if (e.hidden && e.label == 1) e.label = 3;
  EXPECT_THROW(find_panels(d, triangulate_drawing(d)), InvalidInput);
}

}  // namespace
}  // namespace inkshape::core
