#include "inkshape/core/completion/labeled_drawing.h"

#include <gtest/gtest.h>

#include "inkshape/core/completion/hidden_contour.h"
#include "inkshape/core/completion/huffman_validator.h"
#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// The contours the `next` links form: each as its edge count, every edge in exactly one.
std::vector<int> contour_lengths(const LabeledDrawing& d) {
  std::vector<int> lengths;
  std::vector<char> seen(d.edges.size(), 0);
  for (std::size_t k = 0; k < d.edges.size(); ++k) {
    if (seen[k]) continue;
    int n = 0;
    for (std::size_t e = k; !seen[e]; e = static_cast<std::size_t>(d.edges[e].next)) {
      seen[e] = 1;
      ++n;
    }
    lengths.push_back(n);
  }
  return lengths;
}

TEST(LabeledDrawing, AClosedOutlineIsOneLoop) {
  const LabeledDrawing d = label_drawing(find_junctions(sketch("circle")), {});
  ASSERT_EQ(d.vertices.size(), 1u);
  EXPECT_EQ(d.vertices[0].kind, VertexKind::loop);
  ASSERT_EQ(d.edges.size(), 1u);
  EXPECT_EQ(d.edges[0].next, 0);
  EXPECT_EQ(d.edges[0].label, 0);
  EXPECT_FALSE(d.edges[0].hidden);
}

// The bean (seed Figure 3.17): its stroke runs from the visible cusp past the T point and around to
// end there. Split at the T, with the hidden contour through its hidden cusp, it is one contour of
// four edges: two visible (label 0), hidden cusp to visible cusp (1) and tee to hidden cusp (2).
TEST(LabeledDrawing, BeanIsSplitAtItsTeeAndClosedByItsHiddenContour) {
  const ContourJunctions j = find_junctions(sketch("bean"));
  ASSERT_EQ(j.endpoints.size(), 2u);
  const PairCompletion c = complete_pair(j, 0, 1, HiddenCuspTable::bundled());
  ASSERT_EQ(c.rule, PairRule::ok) << pair_rule_name(c.rule);
  const LabeledDrawing d = label_drawing(j, {c.contour});
  int tees = 0, visible_cusps = 0, hidden_cusps = 0;
  for (const auto& v : d.vertices) {
    tees += v.kind == VertexKind::tee;
    visible_cusps += v.kind == VertexKind::visible_cusp;
    hidden_cusps += v.kind == VertexKind::hidden_cusp;
  }
  EXPECT_EQ(tees, 1);
  EXPECT_EQ(visible_cusps, 1);
  EXPECT_EQ(hidden_cusps, 1);
  EXPECT_EQ(contour_lengths(d), std::vector<int>{4});
  std::vector<int> hidden_labels;
  for (const auto& e : d.edges) {
    EXPECT_EQ(d.edges[static_cast<std::size_t>(e.next)].from, e.to);
    if (e.hidden)
      hidden_labels.push_back(e.label);
    else
      EXPECT_EQ(e.label, 0);
  }
  std::sort(hidden_labels.begin(), hidden_labels.end());
  EXPECT_EQ(hidden_labels, (std::vector<int>{1, 2}));
  EXPECT_EQ(huffman_violations(d), std::vector<std::string>{});
}

TEST(LabeledDrawing, EveryEndpointInExactlyOneHiddenContour) {
  const ContourJunctions j = find_junctions(sketch("bean"));
  EXPECT_THROW(label_drawing(j, {}), InvalidInput);
  const PairCompletion c = complete_pair(j, 0, 1, HiddenCuspTable::bundled());
  EXPECT_THROW(label_drawing(j, {c.contour, c.contour}), InvalidInput);
}

}  // namespace
}  // namespace inkshape::core
