#include "inkshape/core/geometry/mesh_topology.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace inkshape::core {

namespace {

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

/// A vertex's link in the compressed rows: the edges opposite to it, (from, to) around it. Its
/// directed edges leave it towards each `from`.
struct Links {
  std::vector<std::uint32_t> start;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  std::size_t size(std::uint32_t v) const { return start[v + 1] - start[v]; }
  const std::pair<std::uint32_t, std::uint32_t>* of(std::uint32_t v) const { return edges.data() + start[v]; }
  /// How many times the directed edge a -> b occurs.
  int count(std::uint32_t a, std::uint32_t b) const {
    return static_cast<int>(std::count_if(of(a), of(a) + size(a), [&](const auto& e) { return e.first == b; }));
  }
};

/// Closedness and orientation from the directed edges: each must appear once, and its reverse
/// once. Returns the number of undirected edges.
std::size_t check_edges(const Links& l, std::size_t nv, bool& closed, bool& oriented) {
  std::size_t edges = 0;
  for (std::uint32_t a = 0; a < nv; ++a)
    for (std::size_t k = 0; k < l.size(a); ++k) {
      const std::uint32_t b = l.of(a)[k].first;
      if (std::any_of(l.of(a), l.of(a) + k, [&](const auto& e) { return e.first == b; })) continue;  // seen
      const int n = l.count(a, b), back = l.count(b, a);
      if (n != 1 || back != 1) oriented = false;
      if (n + back != 2) closed = false;
      if (a < b || back == 0) ++edges;  // each undirected edge once
    }
  return edges;
}

/// Whether a vertex's link (the edges opposite to it, from -> to) is one cycle: every link edge
/// seen exactly once following from -> to. Links are a handful of edges: a linear search each step.
bool link_is_one_cycle(const std::pair<std::uint32_t, std::uint32_t>* l, std::size_t n) {
  if (n == 0) return true;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (l[i].first == l[j].first) return false;  // two edges leave the same link vertex
  std::uint32_t x = l[0].first;
  for (std::size_t steps = 0; steps < n; ++steps) {
    const auto* e = std::find_if(l, l + n, [&](const auto& p) { return p.first == x; });
    if (e == l + n) return false;
    x = e->second;
    if (x == l[0].first) return steps + 1 == n;
  }
  return false;
}

}  // namespace

MeshTopology mesh_topology(const Mesh& mesh) {
  MeshTopology t;
  const std::size_t nv = mesh.positions.size();
  std::vector<char> used(nv, 0);
  Links links;
  links.start.assign(nv + 1, 0);
  UnionFind uf(nv);
  auto degenerate = [](const auto& tri) { return tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]; };
  for (const auto& tri : mesh.triangles) {
    if (tri[0] >= nv || tri[1] >= nv || tri[2] >= nv) return t;  // invalid indices: nothing holds
    if (degenerate(tri)) {
      ++t.degenerate_triangles;
      continue;
    }
    for (int i = 0; i < 3; ++i) ++links.start[tri[i] + 1];
  }
  std::partial_sum(links.start.begin(), links.start.end(), links.start.begin());
  links.edges.resize(links.start.back());
  std::vector<std::uint32_t> fill(links.start.begin(), links.start.end() - 1);
  for (const auto& tri : mesh.triangles) {
    if (degenerate(tri)) continue;
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = tri[i], b = tri[(i + 1) % 3], c = tri[(i + 2) % 3];
      used[a] = 1;
      links.edges[fill[a]++] = {b, c};
      uf.unite(a, b);
    }
  }
  bool closed = true, oriented = true;
  const std::size_t edges = check_edges(links, nv, closed, oriented);
  bool manifold = closed;
  std::size_t vertices = 0;
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    ++vertices;
    if (!link_is_one_cycle(links.of(v), links.size(v))) manifold = false;
  }
  t.closed = closed;
  t.oriented = oriented && closed;
  t.manifold = manifold;
  t.euler_characteristic = static_cast<int>(vertices) - static_cast<int>(edges) +
                           static_cast<int>(mesh.triangles.size() - t.degenerate_triangles);
  std::vector<char> root_seen(nv, 0);
  for (std::uint32_t v = 0; v < nv; ++v)
    if (used[v] && !root_seen[uf.find(v)]) {
      root_seen[uf.find(v)] = 1;
      ++t.components;
    }
  if (t.closed && t.manifold && t.oriented) t.genus = (2 * t.components - t.euler_characteristic) / 2;
  return t;
}

}  // namespace inkshape::core
