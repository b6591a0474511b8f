#include "inkshape/core/contour/sheet_crossings.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <vector>

namespace inkshape::core {

namespace {

/// The planar points of a mesh: vertices with the same x and y are over the same point.
std::vector<int> planar_points(const Mesh& m, int& count) {
  std::vector<std::uint32_t> order(m.positions.size());
  std::iota(order.begin(), order.end(), 0u);
  auto xy = [&](std::uint32_t v) { return std::pair{m.positions[v].x(), m.positions[v].y()}; };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return xy(a) < xy(b); });
  std::vector<int> point(m.positions.size());
  int id = -1;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k == 0 || xy(order[k]) != xy(order[k - 1])) ++id;
    point[order[k]] = id;
  }
  count = id + 1;
  return point;
}

/// The sign of a depth difference, 0 where it is too small to order.
int order_of(double d) { return d > 1e-12 ? 1 : (d < -1e-12 ? -1 : 0); }

/// A surface element with K corners over the planar element `key` (its points, ascending), its
/// vertices in the order of those points.
template <std::size_t K>
struct Over {
  std::array<int, K> key;
  std::array<std::uint32_t, K> v;
};

/// Whether two elements over the same planar element cross: unless their depths differ with one
/// strict sign at every point where they do not share a vertex (and they share fewer than K).
template <std::size_t K>
bool cross(const Mesh& m, const Over<K>& a, const Over<K>& b) {
  int sign = 0;
  std::size_t shared = 0;
  for (std::size_t k = 0; k < K; ++k) {
    if (a.v[k] == b.v[k]) {
      ++shared;
      continue;
    }
    const int s = order_of(m.positions[a.v[k]].z() - m.positions[b.v[k]].z());
    if (s == 0 || (sign != 0 && s != sign)) return true;
    sign = s;
  }
  return shared == K;
}

/// The elements over each planar element, compared pair by pair: how many pairs cross. They are
/// put in rows by their first planar point (a counting sort), and compared within a row when their
/// planar elements are the same.
template <std::size_t K>
std::size_t crossings(const Mesh& m, const std::vector<int>& point, int points,
                      const std::vector<std::array<std::uint32_t, K>>& elements) {
  std::vector<Over<K>> over;
  over.reserve(elements.size());
  std::vector<std::uint32_t> start(static_cast<std::size_t>(points) + 1, 0);
  for (const auto& e : elements) {
    Over<K> o{{}, e};
    std::sort(o.v.begin(), o.v.end(), [&](std::uint32_t a, std::uint32_t b) { return point[a] < point[b]; });
    for (std::size_t k = 0; k < K; ++k) o.key[k] = point[o.v[k]];
    ++start[static_cast<std::size_t>(o.key[0]) + 1];
    over.push_back(o);
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::uint32_t> row(over.size()), fill(start.begin(), start.end() - 1);
  for (std::uint32_t i = 0; i < over.size(); ++i) row[fill[static_cast<std::size_t>(over[i].key[0])]++] = i;
  std::size_t n = 0;
  for (std::size_t p = 0; p + 1 < start.size(); ++p)
    for (std::uint32_t a = start[p]; a < start[p + 1]; ++a)
      for (std::uint32_t b = a + 1; b < start[p + 1]; ++b)
        if (over[row[a]].key == over[row[b]].key) n += cross(m, over[row[a]], over[row[b]]);
  return n;
}

}  // namespace

// docs/contour_surfaces.md §5.
std::size_t count_sheet_crossings(const Mesh& m) {
  int points = 0;
  const std::vector<int> point = planar_points(m, points);
  // Each edge once: the triangles' edges in rows by their lower vertex, repeats dropped in the row.
  std::vector<std::uint32_t> start(m.positions.size() + 1, 0);
  for (const auto& t : m.triangles)
    for (std::size_t c = 0; c < 3; ++c) ++start[std::min(t[c], t[(c + 1) % 3]) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::uint32_t> upper(start.back()), fill(start.begin(), start.end() - 1);
  for (const auto& t : m.triangles)
    for (std::size_t c = 0; c < 3; ++c) upper[fill[std::min(t[c], t[(c + 1) % 3])]++] = std::max(t[c], t[(c + 1) % 3]);
  std::vector<std::array<std::uint32_t, 2>> edges;
  edges.reserve(upper.size() / 2 + 1);
  for (std::uint32_t a = 0; a + 1 < start.size(); ++a)
    for (std::uint32_t k = start[a]; k < start[a + 1]; ++k)
      if (std::find(upper.begin() + start[a], upper.begin() + k, upper[k]) == upper.begin() + k)
        edges.push_back({a, upper[k]});
  std::vector<std::array<std::uint32_t, 1>> vertices(m.positions.size());
  for (std::uint32_t v = 0; v < vertices.size(); ++v) vertices[v] = {v};
  return crossings<3>(m, point, points, m.triangles) + crossings<2>(m, point, points, edges) +
         crossings<1>(m, point, points, vertices);
}

}  // namespace inkshape::core
