#include "inkshape/core/contour/paneling.h"

#include <map>
#include <set>

#include <gtest/gtest.h>

#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/sketch/errors.h"

#include "contour_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

MeshTopology topology(const Paneling& p) {
  Mesh m;
  m.positions.assign(p.vertex_count(), Eigen::Vector3d::Zero());
  for (const auto& t : p.triangles)
    m.triangles.push_back(
        {static_cast<std::uint32_t>(t[0]), static_cast<std::uint32_t>(t[1]), static_cast<std::uint32_t>(t[2])});
  return mesh_topology(m);
}

std::map<VertexKind, std::multiset<std::size_t>> clusters_by_kind(const Paneled& p) {
  std::map<VertexKind, std::multiset<std::size_t>> out;
  for (std::size_t v = 0; v < p.drawing.vertices.size(); ++v)
    out[p.drawing.vertices[v].kind].insert(p.paneling.vertex_clusters[v].size());
  return out;
}

// Williams' surface is closed and of the drawing's genus before any depth is chosen (§1.6).
TEST(Paneling, TheGluedSheetsAreAClosedSurfaceOfTheDrawingsGenus) {
  for (const auto& [d, genus] : {std::pair{labeled("circle"), 0}, std::pair{labeled("bean"), 0},
                                 std::pair{labeled("torus"), 1}, std::pair{tilted_torus(), 1}}) {
    const MeshTopology t = topology(paneled(d).paneling);
    EXPECT_TRUE(t.closed);
    EXPECT_TRUE(t.manifold);
    EXPECT_TRUE(t.oriented);
    EXPECT_EQ(t.genus, genus);
  }
}

// docs/contour_labels.md §1.7: the bean's cusp, hidden cusp and tee each carry two clusters;
// §1.8: the tilted torus repeats the bean on both sides, and its outline's own vertex is one fold.
TEST(Paneling, ClustersAreThoseOfTheHandConstruction) {
  const auto bean = clusters_by_kind(paneled(labeled("bean")));
  EXPECT_EQ(bean.at(VertexKind::visible_cusp), (std::multiset<std::size_t>{2}));
  EXPECT_EQ(bean.at(VertexKind::hidden_cusp), (std::multiset<std::size_t>{2}));
  EXPECT_EQ(bean.at(VertexKind::tee), (std::multiset<std::size_t>{2}));
  const auto torus = clusters_by_kind(paneled(tilted_torus()));
  EXPECT_EQ(torus.at(VertexKind::visible_cusp), (std::multiset<std::size_t>{2, 2}));
  EXPECT_EQ(torus.at(VertexKind::hidden_cusp), (std::multiset<std::size_t>{2, 2}));
  EXPECT_EQ(torus.at(VertexKind::tee), (std::multiset<std::size_t>{2, 2}));
  EXPECT_EQ(torus.at(VertexKind::loop), (std::multiset<std::size_t>{1}));
}

// A fold (label k) joins sheets k and k + 1 of its left panel: its edges have one triangle of each.
TEST(Paneling, EveryFoldEdgeJoinsConsecutiveSheetsOfOnePanel) {
  const Paneled p = paneled(tilted_torus());
  std::map<std::pair<int, int>, std::vector<std::size_t>> faces;
  for (std::size_t f = 0; f < p.paneling.triangles.size(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int a = p.paneling.triangles[f][c], b = p.paneling.triangles[f][(c + 1) % 3];
      faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  ASSERT_FALSE(p.paneling.folds.empty());
  for (const auto& [a, b] : p.paneling.folds) {
    const auto& fs = faces.at({std::min(a, b), std::max(a, b)});
    ASSERT_EQ(fs.size(), 2u);
    EXPECT_EQ(p.paneling.triangle_panel[fs[0]], p.paneling.triangle_panel[fs[1]]);
    EXPECT_EQ(std::abs(p.paneling.triangle_sheet[fs[0]] - p.paneling.triangle_sheet[fs[1]]), 1);
  }
}

// Every stack is a chain front to back: each order pair joins different vertices over one point.
TEST(Paneling, StacksAreOrderedOverOnePoint) {
  const Paneled p = paneled(labeled("bean"));
  ASSERT_FALSE(p.paneling.order.empty());
  for (const auto& [front, back] : p.paneling.order) {
    EXPECT_NE(front, back);
    EXPECT_EQ(p.paneling.point[front], p.paneling.point[back]);
  }
}

}  // namespace
}  // namespace inkshape::core
