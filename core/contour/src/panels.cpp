#include "inkshape/core/contour/panels.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>

#include "inkshape/core/geometry/plane.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

int origin(const LabeledDrawing& d, int h) {
  const DrawingEdge& e = d.edges[static_cast<std::size_t>(h / 2)];
  return h % 2 == 0 ? e.from : e.to;
}

/// The direction a half-edge leaves its origin in: its first triangulation edge.
double leaving_angle(const PlanarTriangulation& t, int h) {
  const std::vector<int>& c = t.edge_chains[static_cast<std::size_t>(h / 2)];
  const int a = h % 2 == 0 ? c[0] : c[c.size() - 1];
  const int b = h % 2 == 0 ? c[1] : c[c.size() - 2];
  const Eigen::Vector2d d = t.points[static_cast<std::size_t>(b)] - t.points[static_cast<std::size_t>(a)];
  return std::atan2(d.y(), d.x());
}

/// next[h]: the half-edge after h on the face to h's left. At h's end, it is the outgoing
/// half-edge just clockwise of h's reverse (the leftmost turn, seed Figure 3.24).
std::vector<int> next_half_edges(const LabeledDrawing& d, const PlanarTriangulation& t) {
  const int n = static_cast<int>(2 * d.edges.size());
  std::vector<std::vector<int>> outgoing(d.vertices.size());
  for (int h = 0; h < n; ++h) outgoing[static_cast<std::size_t>(origin(d, h))].push_back(h);
  std::vector<double> angle(static_cast<std::size_t>(n));
  for (int h = 0; h < n; ++h) angle[static_cast<std::size_t>(h)] = leaving_angle(t, h);
  for (auto& out : outgoing)
    std::sort(out.begin(), out.end(),
              [&](int a, int b) { return angle[static_cast<std::size_t>(a)] < angle[static_cast<std::size_t>(b)]; });
  std::vector<int> next(static_cast<std::size_t>(n));
  for (int h = 0; h < n; ++h) {
    const int twin = h ^ 1;
    const auto& out = outgoing[static_cast<std::size_t>(origin(d, twin))];
    const auto at = std::find(out.begin(), out.end(), twin) - out.begin();
    next[static_cast<std::size_t>(h)] = out[static_cast<std::size_t>((at + out.size() - 1) % out.size())];
  }
  return next;
}

/// The cycle as a polygon of triangulation points (the contours as they were triangulated).
std::vector<Eigen::Vector2d> cycle_polygon(const PlanarTriangulation& t, const std::vector<int>& cycle) {
  std::vector<Eigen::Vector2d> q;
  for (int h : cycle) {
    const auto& c = t.edge_chains[static_cast<std::size_t>(h / 2)];
    if (h % 2 == 0)
      for (std::size_t i = 0; i + 1 < c.size(); ++i) q.push_back(t.points[static_cast<std::size_t>(c[i])]);
    else
      for (std::size_t i = c.size() - 1; i > 0; --i) q.push_back(t.points[static_cast<std::size_t>(c[i])]);
  }
  return q;
}

double signed_area(const std::vector<Eigen::Vector2d>& q) {
  double a = 0;
  for (std::size_t i = 0; i < q.size(); ++i) a += plane::cross(q[i], q[(i + 1) % q.size()]);
  return a / 2;
}

double winding(const std::vector<Eigen::Vector2d>& q, const Eigen::Vector2d& p) {
  double w = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const Eigen::Vector2d a = q[i] - p, b = q[(i + 1) % q.size()] - p;
    w += std::atan2(plane::cross(a, b), a.dot(b));
  }
  return w / (2 * M_PI);
}

/// A point just to the left of a cycle's first half-edge: inside the face the cycle bounds.
Eigen::Vector2d point_left_of(const PlanarTriangulation& t, int h) {
  const std::vector<int>& c = t.edge_chains[static_cast<std::size_t>(h / 2)];
  const Eigen::Vector2d a = t.points[static_cast<std::size_t>(h % 2 == 0 ? c[0] : c[c.size() - 1])];
  const Eigen::Vector2d b = t.points[static_cast<std::size_t>(h % 2 == 0 ? c[1] : c[c.size() - 2])];
  const Eigen::Vector2d m = (a + b) / 2, dir = (b - a).normalized();
  return m + 1e-3 * (b - a).norm() * Eigen::Vector2d(-dir.y(), dir.x());
}

/// Sheets by breadth-first search from the outer face, checking n(left) = n(right) + 2 and
/// 0 <= k <= n(right) on every edge.
void count_sheets(const LabeledDrawing& d, Panels& p) {
  std::vector<int> n(p.panels.size(), -1);
  auto sheets = [&](int f) { return f < 0 ? 0 : n[static_cast<std::size_t>(f)]; };
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t e = 0; e < d.edges.size(); ++e) {
      const int l = p.left[e], r = p.right[e];
      if (l >= 0 && sheets(l) < 0 && sheets(r) >= 0) n[static_cast<std::size_t>(l)] = sheets(r) + 2, changed = true;
      if (r >= 0 && sheets(r) < 0 && l >= 0 && sheets(l) >= 0)
        n[static_cast<std::size_t>(r)] = sheets(l) - 2, changed = true;
    }
  }
  for (std::size_t e = 0; e < d.edges.size(); ++e) {
    const int l = p.left[e], r = p.right[e], k = d.edges[e].label;
    if (l < 0 || sheets(l) != sheets(r) + 2 || sheets(r) < 0 || k < 0 || k > sheets(r))
      throw InvalidInput("find_panels: contour " + std::to_string(e) + " from " +
                         plane::describe(d.vertices[static_cast<std::size_t>(d.edges[e].from)].position) +
                         " has label " + std::to_string(k) + " between " + std::to_string(sheets(r)) + " and " +
                         std::to_string(l < 0 ? 0 : sheets(l)) + " sheets (docs/contour_labels.md §1.2)");
  }
  for (std::size_t f = 0; f < p.panels.size(); ++f) p.panels[f].sheets = n[f];
}

}  // namespace

// seed §3.5.1.
Panels find_panels(const LabeledDrawing& d, const PlanarTriangulation& t) {
  const std::vector<int> next = next_half_edges(d, t);
  std::vector<std::vector<int>> cycles;
  std::vector<int> cycle_of(next.size(), -1);
  for (std::size_t h0 = 0; h0 < next.size(); ++h0) {
    if (cycle_of[h0] >= 0) continue;
    std::vector<int> c;
    for (int h = static_cast<int>(h0); cycle_of[static_cast<std::size_t>(h)] < 0;
         h = next[static_cast<std::size_t>(h)]) {
      cycle_of[static_cast<std::size_t>(h)] = static_cast<int>(cycles.size());
      c.push_back(h);
    }
    cycles.push_back(std::move(c));
  }
  Panels p;
  std::vector<int> face_of_cycle(cycles.size(), -1);
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    polygons.push_back(cycle_polygon(t, cycles[c]));
    const double a = signed_area(polygons.back());
    if (a <= 0) continue;
    face_of_cycle[c] = static_cast<int>(p.panels.size());
    p.panels.push_back({cycles[c], {}, 0, a});
  }
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    if (face_of_cycle[c] >= 0) continue;
    const Eigen::Vector2d q = point_left_of(t, cycles[c].front());
    int best = -1;
    for (std::size_t o = 0; o < cycles.size(); ++o) {
      const int f = face_of_cycle[o];
      if (f < 0 || std::abs(winding(polygons[o], q)) < 0.5) continue;
      if (best < 0 || p.panels[static_cast<std::size_t>(f)].area < p.panels[static_cast<std::size_t>(best)].area)
        best = f;
    }
    face_of_cycle[c] = best;
    if (best >= 0) p.panels[static_cast<std::size_t>(best)].holes.push_back(cycles[c]);
  }
  p.left.assign(d.edges.size(), -1);
  p.right.assign(d.edges.size(), -1);
  for (std::size_t h = 0; h < next.size(); ++h)
    (h % 2 == 0 ? p.left : p.right)[h / 2] = face_of_cycle[static_cast<std::size_t>(cycle_of[h])];
  count_sheets(d, p);
  return p;
}

}  // namespace inkshape::core
