#include "inkshape/core/completion/huffman_validator.h"

#include <cmath>

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

using V = Eigen::Vector2d;

// A circle counter-clockwise as the user sees it (the canvas's y points down), surface inside.
std::vector<V> circle(const V& c, double r, int n = 96) {
  std::vector<V> p;
  for (int i = 0; i <= n; ++i) p.push_back(c + r * V(std::cos(2 * M_PI * i / n), -std::sin(2 * M_PI * i / n)));
  return p;
}

// Lips (seed Figure 3.22's cusp-cusp arc) inside an outline: a visible arc from the cusp at (400,
// 400) to the one at (600, 400) below, the hidden arc (label 1) back above it; both leave the cusps
// tangent to the horizontal. `sharpness` 1.5 is a semicubical cusp; larger hugs longer.
LabeledDrawing lips(double depth, double sharpness, bool hidden_above = true) {
  LabeledDrawing d;
  d.vertices = {
      {VertexKind::loop, V(512, 84)}, {VertexKind::visible_cusp, V(400, 400)}, {VertexKind::visible_cusp, V(600, 400)}};
  std::vector<V> lower, upper;
  const double k = depth / std::pow(0.25, sharpness);
  for (int i = 0; i <= 200; ++i) {
    const double s = i / 200.0, bulge = k * std::pow(s * (1 - s), sharpness);
    lower.push_back(V(400 + 200 * s, 400 + (hidden_above ? bulge : -bulge)));
    upper.push_back(V(600 - 200 * s, 400 - (hidden_above ? bulge : -bulge)));
  }
  d.edges.push_back({circle(V(512, 384), 300), 0, false, 0, 0, 0});
  d.edges.push_back({lower, 0, false, 1, 2, 2});
  d.edges.push_back({upper, 1, true, 2, 1, 1});
  return d;
}

TEST(HuffmanValidator, SheetsAreTwiceTheWindingNumber) {
  LabeledDrawing d;
  d.vertices = {{VertexKind::loop, V(612, 384)}};
  d.edges = {{circle(V(512, 384), 100), 0, false, 0, 0, 0}};
  EXPECT_EQ(sheets_at(d, V(512, 384)), 2);
  EXPECT_EQ(sheets_at(d, V(700, 384)), 0);
  EXPECT_EQ(huffman_violations(d), std::vector<std::string>{});
  // Clockwise, the inside would have -2 sheets.
  std::reverse(d.edges[0].points.begin(), d.edges[0].points.end());
  EXPECT_EQ(sheets_at(d, V(512, 384)), -2);
  EXPECT_FALSE(huffman_violations(d).empty());
}

TEST(HuffmanValidator, LipsInsideAnOutlineAreConsistent) {
  EXPECT_EQ(huffman_violations(lips(15, 1.5)), std::vector<std::string>{});
  EXPECT_EQ(sheets_at(lips(15, 1.5), V(500, 400)), 4);
}

// The branches of a cusp are tangent: near it they are closer than any fixed offset, and sharper
// cusps hug longer. The checks must still see a consistent drawing.
TEST(HuffmanValidator, TangentBranchesAreJudgedWhereTheyPart) {
  EXPECT_EQ(huffman_violations(lips(15, 3.0)), std::vector<std::string>{});
  EXPECT_EQ(huffman_violations(lips(4, 3.0)), std::vector<std::string>{});
}

TEST(HuffmanValidator, ViolationsAreNamed) {
  auto has = [](const std::vector<std::string>& v, const std::string& what) {
    for (const auto& s : v)
      if (s.find(what) != std::string::npos) return true;
    return false;
  };
  // The hidden arc below the visible one: the leaving branch is on the wrong side at both cusps.
  EXPECT_TRUE(has(huffman_violations(lips(15, 1.5, false)), "the leaving branch lies on the right"));
  // A hidden edge labelled 0, and labels that do not step by one at a cusp.
  LabeledDrawing zero = lips(15, 1.5);
  zero.edges[2].label = 0;
  EXPECT_TRUE(has(huffman_violations(zero), "is hidden with label 0"));
  LabeledDrawing three = lips(15, 1.5);
  three.edges[2].label = 3;
  EXPECT_TRUE(has(huffman_violations(three), "differ by other than 1"));
  // A contour that does not close.
  LabeledDrawing open = lips(15, 1.5);
  open.edges[2].next = 0;
  EXPECT_TRUE(has(huffman_violations(open), "the contour is open"));
  // One cusp on a closed contour: make one of the lips' cusps a plain vertex.
  LabeledDrawing odd = lips(15, 1.5);
  odd.vertices[1].kind = VertexKind::loop;
  EXPECT_TRUE(has(huffman_violations(odd), "(odd)"));
}

}  // namespace
}  // namespace inkshape::core
