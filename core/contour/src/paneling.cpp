#include "inkshape/core/contour/paneling.h"

#include <algorithm>
#include <numeric>
#include <set>
#include <string>
#include <unordered_map>

#include "inkshape/core/geometry/plane.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

std::uint64_t key(int a, int b) { return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b); }
std::uint64_t undirected(int a, int b) { return a < b ? key(a, b) : key(b, a); }

struct Segment {
  int edge, from, to;  // the contour edge and the direction it runs in
};

struct Sector {
  int point, panel;
  int start_ray, end_ray;  // the triangulation points bounding it, counter-clockwise
};

/// The triangulation's sectors (seed §3.5.2-3.5.3): the fans of triangles around each point
/// between consecutive contour edges (or the triangulation's hull).
class Sectors {
 public:
  Sectors(const PlanarTriangulation& t, const std::unordered_map<std::uint64_t, Segment>& segments,
          const std::vector<int>& triangle_panel);
  int of(std::size_t triangle, int corner) const { return of_[triangle][static_cast<std::size_t>(corner)]; }
  /// The sector at p that starts (ends) at the ray towards w, or -1 (the outside of the hull).
  int starting(int p, int w) const { return find(start_, p, w); }
  int ending(int p, int w) const { return find(end_, p, w); }
  const std::vector<Sector>& all() const { return sectors_; }
  const std::vector<int>& at(int p) const { return at_[static_cast<std::size_t>(p)]; }

 private:
  static int find(const std::unordered_map<std::uint64_t, int>& m, int p, int w) {
    const auto it = m.find(key(p, w));
    return it == m.end() ? -1 : it->second;
  }
  void walk(const PlanarTriangulation& t, int p, const std::vector<std::pair<int, int>>& fan, std::size_t first,
            const std::unordered_map<std::uint64_t, Segment>& segments, const std::vector<int>& triangle_panel);

  std::vector<std::array<int, 3>> of_;
  std::vector<Sector> sectors_;
  std::vector<std::vector<int>> at_;
  std::unordered_map<std::uint64_t, int> start_, end_;
};

Sectors::Sectors(const PlanarTriangulation& t, const std::unordered_map<std::uint64_t, Segment>& segments,
                 const std::vector<int>& triangle_panel)
    : of_(t.triangles.size(), {-1, -1, -1}), at_(t.points.size()) {
  std::vector<std::vector<std::pair<int, int>>> fans(t.points.size());  // (triangle, corner)
  for (std::size_t i = 0; i < t.triangles.size(); ++i)
    for (int c = 0; c < 3; ++c)
      fans[static_cast<std::size_t>(t.triangles[i][static_cast<std::size_t>(c)])].push_back({static_cast<int>(i), c});
  for (std::size_t p = 0; p < fans.size(); ++p) {
    const auto& fan = fans[p];
    auto ray = [&](std::size_t k, int offset) {
      return t
          .triangles[static_cast<std::size_t>(fan[k].first)][static_cast<std::size_t>((fan[k].second + offset) % 3)];
    };
    for (std::size_t k = 0; k < fan.size(); ++k) {
      const int s = ray(k, 1);
      bool begins = segments.count(undirected(static_cast<int>(p), s)) > 0;
      if (!begins)
        begins = std::none_of(fan.begin(), fan.end(), [&](const auto& f) {
          return t.triangles[static_cast<std::size_t>(f.first)][static_cast<std::size_t>((f.second + 2) % 3)] == s;
        });
      if (begins) walk(t, static_cast<int>(p), fan, k, segments, triangle_panel);
    }
    if (!fan.empty() && of_[static_cast<std::size_t>(fan[0].first)][static_cast<std::size_t>(fan[0].second)] < 0)
      walk(t, static_cast<int>(p), fan, 0, segments, triangle_panel);  // a full fan with no contour through it
  }
}

void Sectors::walk(const PlanarTriangulation& t, int p, const std::vector<std::pair<int, int>>& fan, std::size_t first,
                   const std::unordered_map<std::uint64_t, Segment>& segments, const std::vector<int>& triangle_panel) {
  const int id = static_cast<int>(sectors_.size());
  const auto& t0 = t.triangles[static_cast<std::size_t>(fan[first].first)];
  Sector s{p, triangle_panel[static_cast<std::size_t>(fan[first].first)],
           t0[static_cast<std::size_t>((fan[first].second + 1) % 3)], -1};
  std::size_t k = first;
  while (true) {
    of_[static_cast<std::size_t>(fan[k].first)][static_cast<std::size_t>(fan[k].second)] = id;
    const int end =
        t.triangles[static_cast<std::size_t>(fan[k].first)][static_cast<std::size_t>((fan[k].second + 2) % 3)];
    s.end_ray = end;
    if (segments.count(undirected(p, end))) break;
    const auto next = std::find_if(fan.begin(), fan.end(), [&](const auto& f) {
      return t.triangles[static_cast<std::size_t>(f.first)][static_cast<std::size_t>((f.second + 1) % 3)] == end;
    });
    if (next == fan.end() || static_cast<std::size_t>(next - fan.begin()) == first) break;
    k = static_cast<std::size_t>(next - fan.begin());
  }
  start_[key(p, s.start_ray)] = id;
  end_[key(p, s.end_ray)] = id;
  sectors_.push_back(s);
  at_[static_cast<std::size_t>(p)].push_back(id);
}

std::unordered_map<std::uint64_t, Segment> contour_segments(const PlanarTriangulation& t) {
  std::unordered_map<std::uint64_t, Segment> m;
  for (std::size_t e = 0; e < t.edge_chains.size(); ++e) {
    const auto& c = t.edge_chains[e];
    for (std::size_t j = 0; j + 1 < c.size(); ++j)
      m[undirected(c[j], c[j + 1])] = {static_cast<int>(e), c[j], c[j + 1]};
  }
  return m;
}

/// The panel of every triangle: regions flooded across non-contour edges, each named by the
/// panel on the side of the contour edges it touches. Throws InvalidInput on a disagreement.
std::vector<int> triangle_panels(const PlanarTriangulation& t,
                                 const std::unordered_map<std::uint64_t, Segment>& segments, const Panels& panels) {
  std::unordered_map<std::uint64_t, int> by_directed_edge;
  for (std::size_t i = 0; i < t.triangles.size(); ++i)
    for (int c = 0; c < 3; ++c)
      by_directed_edge[key(t.triangles[i][static_cast<std::size_t>(c)],
                           t.triangles[i][static_cast<std::size_t>((c + 1) % 3)])] = static_cast<int>(i);
  std::vector<int> panel(t.triangles.size(), -2);
  for (std::size_t seed = 0; seed < t.triangles.size(); ++seed) {
    if (panel[seed] != -2) continue;
    std::vector<int> region{static_cast<int>(seed)}, stack{static_cast<int>(seed)};
    panel[seed] = -3;
    int named = -2;
    while (!stack.empty()) {
      const auto& tri = t.triangles[static_cast<std::size_t>(stack.back())];
      stack.pop_back();
      for (int c = 0; c < 3; ++c) {
        const int a = tri[static_cast<std::size_t>(c)], b = tri[static_cast<std::size_t>((c + 1) % 3)];
        const auto seg = segments.find(undirected(a, b));
        if (seg != segments.end()) {
          const int e = seg->second.edge;
          const int side = seg->second.from == a ? panels.left[static_cast<std::size_t>(e)]
                                                 : panels.right[static_cast<std::size_t>(e)];
          if (named != -2 && named != side)
            throw InvalidInput("build_paneling: a region touches two panels at " + std::to_string(e));
          named = side;
          continue;
        }
        const auto other = by_directed_edge.find(key(b, a));
        if (other == by_directed_edge.end() || panel[static_cast<std::size_t>(other->second)] != -2) continue;
        panel[static_cast<std::size_t>(other->second)] = -3;
        region.push_back(other->second);
        stack.push_back(other->second);
      }
    }
    for (int r : region) panel[static_cast<std::size_t>(r)] = named == -2 ? -1 : named;
  }
  return panel;
}

class Corners {
 public:
  Corners(const std::vector<Sector>& sectors, const Panels& panels) {
    for (const Sector& s : sectors) {
      base_.push_back(static_cast<int>(parent_.size()));
      const int n = s.panel < 0 ? 0 : panels.panels[static_cast<std::size_t>(s.panel)].sheets;
      sheets_.push_back(n);
      for (int i = 0; i < n; ++i) parent_.push_back(static_cast<int>(parent_.size()));
    }
  }
  int sheets(int sector) const { return sector < 0 ? 0 : sheets_[static_cast<std::size_t>(sector)]; }
  int corner(int sector, int sheet) const { return base_[static_cast<std::size_t>(sector)] + sheet; }
  int root(int c) {
    while (parent_[static_cast<std::size_t>(c)] != c)
      c = parent_[static_cast<std::size_t>(c)] =
          parent_[static_cast<std::size_t>(parent_[static_cast<std::size_t>(c)])];
    return c;
  }
  void join(int a, int b) { parent_[static_cast<std::size_t>(root(a))] = root(b); }
  std::size_t size() const { return parent_.size(); }

 private:
  std::vector<int> parent_, base_, sheets_;
};

/// The gluing across a contour edge with label k (docs/contour_labels.md §1.3).
void glue(Corners& corners, int left, int right, int k, const LabeledDrawing& d, int edge) {
  const int nl = corners.sheets(left), nr = corners.sheets(right);
  if (left < 0 || nl != nr + 2 || k < 0 || k > nr)
    throw InvalidInput(
        "build_paneling: contour " + std::to_string(edge) + " from " +
        plane::describe(d.vertices[static_cast<std::size_t>(d.edges[static_cast<std::size_t>(edge)].from)].position) +
        " has label " + std::to_string(k) + " between " + std::to_string(nr) + " and " + std::to_string(nl) +
        " sheets");
  for (int i = 0; i < k; ++i) corners.join(corners.corner(left, i), corners.corner(right, i));
  corners.join(corners.corner(left, k), corners.corner(left, k + 1));
  for (int i = k + 2; i < nl; ++i) corners.join(corners.corner(left, i), corners.corner(right, i - 2));
}

using SegmentMap = std::unordered_map<std::uint64_t, Segment>;

/// The surface vertex of every (sector, sheet): the union-find classes, numbered.
struct Clusters {
  std::vector<std::vector<int>> of_sector;
  int at(int sector, int sheet) const {
    return of_sector[static_cast<std::size_t>(sector)][static_cast<std::size_t>(sheet)];
  }
};

Clusters number_clusters(Corners& corners, const Sectors& sectors, Paneling& out) {
  Clusters c;
  std::vector<int> id(corners.size(), -1);
  for (std::size_t s = 0; s < sectors.all().size(); ++s) {
    c.of_sector.emplace_back();
    for (int i = 0; i < corners.sheets(static_cast<int>(s)); ++i) {
      int& v = id[static_cast<std::size_t>(corners.root(corners.corner(static_cast<int>(s), i)))];
      if (v < 0) {
        v = static_cast<int>(out.point.size());
        out.point.push_back(sectors.all()[s].point);
      }
      c.of_sector.back().push_back(v);
    }
  }
  return c;
}

/// +1 when sheet s of the sector is the front sheet of a fold bounding it, -1 the back one.
signed char fold_side(const LabeledDrawing& d, const SegmentMap& segments, const Sector& sec, int s) {
  int side = 0;
  for (const auto& [ray, left_when_from_p] : {std::pair{sec.start_ray, true}, std::pair{sec.end_ray, false}}) {
    const auto seg = segments.find(undirected(sec.point, ray));
    if (seg == segments.end() || (seg->second.from == sec.point) != left_when_from_p) continue;
    const int k = d.edges[static_cast<std::size_t>(seg->second.edge)].label;
    const int v = s == k ? 1 : s == k + 1 ? -1 : 0;
    if (v != 0 && side != 0 && side != v) return 0;  // the tip of a cusp's wedge: front of one fold, back of the next
    if (v != 0) side = v;
  }
  return static_cast<signed char>(side);
}

void add_triangles(Paneling& out, const LabeledDrawing& d, const PlanarTriangulation& t, const SegmentMap& segments,
                   const Sectors& sectors, const std::vector<int>& triangle_panel, const Clusters& c) {
  for (std::size_t i = 0; i < t.triangles.size(); ++i) {
    const int s0 = sectors.of(i, 0), s1 = sectors.of(i, 1), s2 = sectors.of(i, 2);
    const int n = static_cast<int>(c.of_sector[static_cast<std::size_t>(s0)].size());
    for (int s = 0; s < n; ++s) {
      std::array<int, 3> v{c.at(s0, s), c.at(s1, s), c.at(s2, s)};
      std::array<signed char, 3> side{};
      for (int k = 0; k < 3; ++k)
        side[static_cast<std::size_t>(k)] =
            fold_side(d, segments, sectors.all()[static_cast<std::size_t>(sectors.of(i, k))], s);
      if (s % 2 == 1) {
        std::swap(v[1], v[2]);
        std::swap(side[1], side[2]);
      }
      out.triangles.push_back(v);
      out.corner_side.push_back(side);
      out.triangle_sheet.push_back(s);
      out.triangle_panel.push_back(triangle_panel[i]);
      out.triangle_source.push_back(static_cast<int>(i));
    }
  }
}

void add_order(Paneling& out, const Sectors& sectors, const Clusters& c) {
  std::set<std::pair<int, int>> order;
  for (std::size_t s = 0; s < sectors.all().size(); ++s) {
    const auto& stack = c.of_sector[s];
    for (std::size_t i = 0; i + 1 < stack.size(); ++i)
      if (stack[i] != stack[i + 1]) order.insert({stack[i], stack[i + 1]});
  }
  out.order.assign(order.begin(), order.end());
}

/// The folds, and the copies of every drawing edge along its chain (seed §3.6).
void add_folds_and_copies(Paneling& out, const LabeledDrawing& d, const PlanarTriangulation& t, const Sectors& sectors,
                          const Clusters& c) {
  out.on_fold.assign(out.point.size(), false);
  out.on_contour.assign(out.point.size(), false);
  for (std::size_t e = 0; e < t.edge_chains.size(); ++e) {
    const auto& ch = t.edge_chains[e];
    std::vector<int> left;  // the sector on the chain's left at each of its points
    for (std::size_t j = 0; j + 1 < ch.size(); ++j) left.push_back(sectors.starting(ch[j], ch[j + 1]));
    left.push_back(sectors.ending(ch.back(), ch[ch.size() - 2]));
    const int k = d.edges[e].label;
    for (std::size_t j = 0; j + 1 < ch.size(); ++j) {
      const int a = c.at(left[j], k), b = c.at(left[j + 1], k);
      out.folds.push_back({a, b});
      out.on_fold[static_cast<std::size_t>(a)] = out.on_fold[static_cast<std::size_t>(b)] = true;
    }
    std::set<std::vector<int>> copies;
    for (std::size_t s = 0; s < c.of_sector[static_cast<std::size_t>(left[0])].size(); ++s) {
      std::vector<int> chain;
      for (int sec : left) chain.push_back(c.at(sec, static_cast<int>(s)));
      for (int v : chain) out.on_contour[static_cast<std::size_t>(v)] = true;
      copies.insert(std::move(chain));
    }
    out.edge_copies.emplace_back(copies.begin(), copies.end());
  }
}

void add_vertex_clusters(Paneling& out, const PlanarTriangulation& t, const Sectors& sectors, const Clusters& c) {
  for (int p : t.vertex_points) {
    std::set<int> ids;
    for (int sec : sectors.at(p))
      for (int v : c.of_sector[static_cast<std::size_t>(sec)]) ids.insert(v);
    out.vertex_clusters.emplace_back(ids.begin(), ids.end());
  }
}

}  // namespace

// seed §3.5.3.
Paneling build_paneling(const LabeledDrawing& d, const PlanarTriangulation& t, const Panels& panels) {
  const SegmentMap segments = contour_segments(t);
  const std::vector<int> triangle_panel = triangle_panels(t, segments, panels);
  const Sectors sectors(t, segments, triangle_panel);
  Corners corners(sectors.all(), panels);
  for (const auto& [k, s] : segments) {
    const int label = d.edges[static_cast<std::size_t>(s.edge)].label;
    glue(corners, sectors.starting(s.from, s.to), sectors.ending(s.from, s.to), label, d, s.edge);
    glue(corners, sectors.ending(s.to, s.from), sectors.starting(s.to, s.from), label, d, s.edge);
  }
  Paneling out;
  const Clusters clusters = number_clusters(corners, sectors, out);
  add_triangles(out, d, t, segments, sectors, triangle_panel, clusters);
  add_order(out, sectors, clusters);
  add_folds_and_copies(out, d, t, sectors, clusters);
  add_vertex_clusters(out, t, sectors, clusters);
  return out;
}

}  // namespace inkshape::core
