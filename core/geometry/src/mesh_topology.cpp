#include "inkshape/core/geometry/mesh_topology.h"

#include <map>
#include <numeric>
#include <unordered_map>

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

}  // namespace

MeshTopology mesh_topology(const Mesh& mesh) {
  MeshTopology t;
  const std::size_t nv = mesh.positions.size();
  std::vector<char> used(nv, 0);
  // Directed edge counts, keyed by (from, to).
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(mesh.triangles.size() * 3);
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; };
  // Each vertex's link: the edges opposite to it, as (from, to) around the vertex.
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> link(nv);
  UnionFind uf(nv);
  for (const auto& tri : mesh.triangles) {
    if (tri[0] >= nv || tri[1] >= nv || tri[2] >= nv) return t;  // invalid indices: nothing holds
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      ++t.degenerate_triangles;
      continue;
    }
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = tri[i], b = tri[(i + 1) % 3], c = tri[(i + 2) % 3];
      used[a] = 1;
      ++directed[key(a, b)];
      link[a].push_back({b, c});
      uf.unite(a, b);
    }
  }
  std::size_t edges = 0;
  bool closed = true, oriented = true;
  for (const auto& [k, count] : directed) {
    const auto a = static_cast<std::uint32_t>(k >> 32), b = static_cast<std::uint32_t>(k & 0xFFFFFFFFu);
    const auto rev = directed.find(key(b, a));
    const int back = rev == directed.end() ? 0 : rev->second;
    if (count != 1 || back != 1) oriented = false;
    if (count + back != 2) closed = false;
    if (a < b || back == 0) ++edges;  // count each undirected edge once
  }
  bool manifold = closed;
  std::size_t vertices = 0;
  std::map<std::uint32_t, int> component_chi;
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    ++vertices;
    // The link must be one cycle: follow from -> to, and see every link edge exactly once.
    const auto& l = link[v];
    std::unordered_map<std::uint32_t, std::uint32_t> next;
    bool ok = true;
    for (const auto& [from, to] : l) ok = next.emplace(from, to).second && ok;
    if (ok && !l.empty()) {
      std::uint32_t x = l[0].first;
      std::size_t steps = 0;
      do {
        auto it = next.find(x);
        if (it == next.end()) {
          ok = false;
          break;
        }
        x = it->second;
        ++steps;
      } while (x != l[0].first && steps <= l.size());
      ok = ok && steps == l.size();
    }
    if (!ok) manifold = false;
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
