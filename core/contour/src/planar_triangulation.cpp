#include "inkshape/core/contour/planar_triangulation.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_no_edge_refinement_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "inkshape/core/completion/huffman_validator.h"
#include "inkshape/core/geometry/plane.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

// The only file that sees CGAL's 2D triangulations (docs/architecture.md, "Dependencies").
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using CdtPlus = CGAL::Constrained_triangulation_plus_2<Cdt>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CdtPlus>;
using Point = K::Point_2;

double drawing_diagonal(const LabeledDrawing& d) {
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const DrawingEdge& e : d.edges)
    for (const Eigen::Vector2d& p : e.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  return lo.x() <= hi.x() ? (hi - lo).norm() : 0.0;
}

/// A labeled drawing as surface_from_labeled_drawing may be handed one: every point finite, every
/// edge between vertices that exist and with at least two points. Throws InvalidInput.
void check_drawing(const LabeledDrawing& d) {
  if (d.edges.empty()) throw InvalidInput("triangulate_drawing: the drawing has no contours");
  for (std::size_t v = 0; v < d.vertices.size(); ++v)
    if (!d.vertices[v].position.allFinite())
      throw InvalidInput("triangulate_drawing: vertex " + std::to_string(v) + " is not at a finite position");
  const int n = static_cast<int>(d.vertices.size()), edges = static_cast<int>(d.edges.size());
  for (std::size_t i = 0; i < d.edges.size(); ++i) {
    const DrawingEdge& e = d.edges[i];
    const std::string name = "triangulate_drawing: edge " + std::to_string(i);
    if (e.from < 0 || e.from >= n || e.to < 0 || e.to >= n || e.next < -1 || e.next >= edges)
      throw InvalidInput(name + " names a vertex or an edge that does not exist");
    if (e.points.size() < 2) throw InvalidInput(name + " has fewer than 2 points");
    if (e.label < 0) throw InvalidInput(name + " has a negative label");
    for (const Eigen::Vector2d& p : e.points)
      if (!p.allFinite()) throw InvalidInput(name + " has a point that is not finite");
  }
}

/// The contour sampling and triangle size: 1/60 of the drawing's diagonal in [3, 12] px, and no
/// finer than keeps the triangles over the drawing's bounding box to about max_triangles (a
/// drawing 100,000 px across would otherwise make 10^8 of them).
double default_spacing(const LabeledDrawing& d, const PlanarTriangulationOptions& o) {
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const DrawingEdge& e : d.edges)
    for (const Eigen::Vector2d& p : e.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector2d size = (hi - lo).cwiseMax(Eigen::Vector2d::Zero());
  // The mesher's triangles are about (1.25 spacing)^2 / 2 in area.
  const double bounded = 1.25 * std::sqrt(2 * size.x() * size.y() / static_cast<double>(o.max_triangles));
  return std::max(std::clamp(drawing_diagonal(d) / 60.0, 3.0, 12.0), bounded);
}

/// The edge's polyline in plane coordinates, its ends exactly on its vertices, resampled to equal
/// arc-length steps close to `spacing` (at least 2 segments, 3 for a loop).
std::vector<Eigen::Vector2d> resampled_edge(const LabeledDrawing& d, const DrawingEdge& e, double spacing) {
  std::vector<Eigen::Vector2d> q;
  for (const Eigen::Vector2d& p : e.points) q.push_back(to_plane(p));
  q.front() = to_plane(d.vertices[static_cast<std::size_t>(e.from)].position);
  q.back() = to_plane(d.vertices[static_cast<std::size_t>(e.to)].position);
  std::vector<double> s{0.0};
  for (std::size_t i = 1; i < q.size(); ++i) s.push_back(s.back() + (q[i] - q[i - 1]).norm());
  const int min_segments = e.from == e.to ? 3 : 2;
  const int n = std::max(min_segments, static_cast<int>(std::lround(s.back() / spacing)));
  std::vector<Eigen::Vector2d> out{q.front()};
  std::size_t j = 1;
  for (int k = 1; k < n; ++k) {
    const double target = s.back() * k / n;
    while (j + 1 < q.size() && s[j] < target) ++j;
    const double len = s[j] - s[j - 1];
    const double t = len > 0 ? (target - s[j - 1]) / len : 0.0;
    out.push_back(q[j - 1] + t * (q[j] - q[j - 1]));
  }
  out.push_back(q.back());
  return out;
}

/// The signed distance from p to a polyline (positive on its left) and the nearest point on it.
std::pair<double, Eigen::Vector2d> side_of(const std::vector<Eigen::Vector2d>& f, const Eigen::Vector2d& p) {
  double best = 1e300, side = 1;
  Eigen::Vector2d at = f.front();
  for (std::size_t i = 1; i < f.size(); ++i) {
    const Eigen::Vector2d a = f[i - 1], ab = f[i] - f[i - 1];
    const double t = plane::segment_parameter(a, f[i], p);
    const Eigen::Vector2d q = a + t * ab;
    if ((p - q).norm() < best) {
      best = (p - q).norm();
      at = q;
      side = plane::cross(ab, p - q) >= 0 ? 1 : -1;
    }
  }
  return {side * best, at};
}

/// At a cusp the two branches leave tangent to each other, each on the other's left (seed
/// Figure 3.6; docs/contour_labels.md §2, rule 2), and the completion lets the hidden one hug the
/// visible one within a pixel there (Rule 4's allowance). Sampled, they can cross; this moves the
/// hidden (at a hidden cusp: the leaving) branch's samples near the cusp onto the right side, at
/// least min(spacing / 2, 15 % of their distance from the cusp) away.
void separate_cusp_branches(const LabeledDrawing& d, std::vector<std::vector<Eigen::Vector2d>>& lines, double spacing) {
  for (std::size_t v = 0; v < d.vertices.size(); ++v) {
    const VertexKind kind = d.vertices[v].kind;
    if (kind != VertexKind::visible_cusp && kind != VertexKind::hidden_cusp) continue;
    int arriving = -1, leaving = -1;
    for (std::size_t e = 0; e < d.edges.size(); ++e) {
      if (d.edges[e].to == static_cast<int>(v)) arriving = static_cast<int>(e);
      if (d.edges[e].from == static_cast<int>(v)) leaving = static_cast<int>(e);
    }
    if (arriving < 0 || leaving < 0) continue;
    const bool move_leaving = d.edges[static_cast<std::size_t>(leaving)].hidden;
    std::vector<Eigen::Vector2d>& m = lines[static_cast<std::size_t>(move_leaving ? leaving : arriving)];
    const std::vector<Eigen::Vector2d>& f = lines[static_cast<std::size_t>(move_leaving ? arriving : leaving)];
    const Eigen::Vector2d cusp = to_plane(d.vertices[v].position);
    for (std::size_t k = 1; k + 1 < m.size() && k < m.size() / 2; ++k) {
      Eigen::Vector2d& p = move_leaving ? m[k] : m[m.size() - 1 - k];
      const double gap = std::min(0.5 * spacing, 0.15 * (p - cusp).norm());
      const auto [dist, at] = side_of(f, p);
      if (dist >= gap) continue;
      const Eigen::Vector2d off = p - at;
      Eigen::Vector2d left = off.norm() > 1e-9 ? Eigen::Vector2d(dist >= 0 ? off.normalized() : -off.normalized())
                                               : Eigen::Vector2d(p - cusp).normalized();
      p = at + gap * left;
    }
  }
}

/// Whether v is a point of a contour (an end of a constrained edge).
bool on_contour(const CdtPlus& cdt, CdtPlus::Vertex_handle v) {
  auto e = cdt.incident_edges(v), done = e;
  if (e == nullptr) return false;
  do
    if (!cdt.is_infinite(*e) && cdt.is_constrained(*e)) return true;
  while (++e != done);
  return false;
}

/// Rows of points along the left (surface) side of every contour, at fractions of the spacing
/// that grow quadratically: every contour is a fold, where the inflation rises as sqrt(distance)
/// (energy_inflation.h), so rows at distances d_j ~ j^2 give the surface evenly spaced rings in 3D
/// (ours; the seed remeshes in 3D instead, §3.7.1). Every other row sits between the contour's
/// points: rows of points straight above each other make rectangles, whose four corners lie on one
/// circle, and Delaunay then joins a fold edge to any row, not the nearest (docs/contour_surfaces.md
/// §1). Only beside contours with two sheets on their
/// left (a rim with nothing passing through: more sheets would be flat there and the rows thin in
/// 3D too), and not near the drawing's vertices, where contours meet. Returns the points added.
std::vector<CdtPlus::Vertex_handle> add_fold_rows(CdtPlus& cdt, const LabeledDrawing& d,
                                                  const std::vector<std::vector<Eigen::Vector2d>>& lines,
                                                  double spacing, const std::vector<double>& fractions) {
  std::vector<CdtPlus::Vertex_handle> added;
  std::vector<Eigen::Vector2d> corners;
  for (const DrawingVertex& v : d.vertices) corners.push_back(to_plane(v.position));
  for (const auto& q : lines) {
    const std::size_t mid = q.size() / 2;
    const Eigen::Vector2d along = (q[mid + 1] - q[mid - 1]).normalized();
    const Eigen::Vector2d beside = q[mid] + 0.25 * spacing * Eigen::Vector2d(-along.y(), along.x());
    if (sheets_at(d, {beside.x(), -beside.y()}) != 2) continue;
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
      const bool near_vertex = std::any_of(corners.begin(), corners.end(),
                                           [&](const Eigen::Vector2d& c) { return (c - q[i]).norm() < 2 * spacing; });
      if (near_vertex) continue;
      const Eigen::Vector2d t = (q[i + 1] - q[i - 1]).normalized();
      const Eigen::Vector2d left(-t.y(), t.x());
      for (std::size_t j = 0; j < fractions.size(); ++j) {
        const Eigen::Vector2d at = j % 2 == 0 ? q[i] : Eigen::Vector2d(0.5 * (q[i] + q[i + 1]));
        const Eigen::Vector2d p = at + fractions[j] * spacing * left;
        added.push_back(cdt.insert(Point(p.x(), p.y())));
      }
    }
  }
  return added;
}

/// Removes the refinement's points closer than `clearance` to a row point: the rows come after the
/// refinement, and a refinement point just beside the outermost row (at the spacing) made
/// triangles with an angle under 5 degrees in 3D (docs/contour_surfaces.md §1). The nearest
/// neighbour of a point is among its Delaunay neighbours, so only those are looked at.
void clear_refinement_near_rows(CdtPlus& cdt, const std::vector<CdtPlus::Vertex_handle>& rows, double clearance) {
  std::set<CdtPlus::Vertex_handle> row_set(rows.begin(), rows.end());
  std::vector<CdtPlus::Vertex_handle> doomed;
  for (auto v : cdt.finite_vertex_handles()) {
    if (row_set.count(v) || on_contour(cdt, v)) continue;
    auto n = cdt.incident_vertices(v), done = n;
    do
      if (!cdt.is_infinite(n) && row_set.count(n) &&
          CGAL::squared_distance(n->point(), v->point()) < clearance * clearance) {
        doomed.push_back(v);
        break;
      }
    while (++n != done);
  }
  for (auto v : doomed) cdt.remove(v);
}

/// Where to split the chord opposite corner `i` of face `f`: its midpoint, unless a triangle on
/// either side is flat, its third corner near that midpoint (three samples of a straight piece of
/// contour, the chord joining the outer two): the midpoint would then fall a rounding error from
/// the middle sample, and the sheets over the two points make a vertical triangle. Then the
/// centroid of the triangle on the chord's other side, which takes the flat one away.
std::optional<Point> chord_split_point(const CdtPlus& cdt, CdtPlus::Face_handle f, int i) {
  const auto a = f->vertex(CdtPlus::cw(i)), b = f->vertex(CdtPlus::ccw(i));
  const Point mid = CGAL::midpoint(a->point(), b->point());
  const double near = 0.1 * std::sqrt(CGAL::to_double(CGAL::squared_distance(a->point(), b->point())));
  const CdtPlus::Face_handle g = f->neighbor(i);
  const auto c = f->vertex(i), e = g->vertex(g->index(f));
  auto flat = [&](CdtPlus::Vertex_handle apex) {
    return !cdt.is_infinite(apex) && std::sqrt(CGAL::to_double(CGAL::squared_distance(apex->point(), mid))) < near;
  };
  if (!flat(c) && !flat(e)) return mid;
  const CdtPlus::Face_handle other = flat(c) ? g : f;
  if (cdt.is_infinite(other) || (flat(c) && flat(e))) return std::nullopt;
  return CGAL::centroid(other->vertex(0)->point(), other->vertex(1)->point(), other->vertex(2)->point());
}

/// Splits every chord (both ends on contours, not itself a contour) at its midpoint
/// (chord_split_point), inside the drawing or out (the meshed domain's marks do not follow later
/// insertions). Delaunay insertion only makes edges at the new point, so a pass leaves no chord
/// but where a midpoint fell on one.
std::size_t split_chords(CdtPlus& cdt) {
  std::vector<Point> midpoints;
  for (auto e : cdt.finite_edges()) {
    const auto f = e.first;
    if (cdt.is_constrained(e)) continue;
    const auto a = f->vertex(CdtPlus::cw(e.second)), b = f->vertex(CdtPlus::ccw(e.second));
    if (!on_contour(cdt, a) || !on_contour(cdt, b)) continue;
    if (const std::optional<Point> at = chord_split_point(cdt, f, e.second)) midpoints.push_back(*at);
  }
  for (const Point& p : midpoints) cdt.insert(p);
  return midpoints.size();
}

PlanarTriangulation collect(const CdtPlus& cdt, const std::vector<CdtPlus::Constraint_id>& constraints,
                            const std::vector<CdtPlus::Vertex_handle>& vertex_handles) {
  PlanarTriangulation out;
  std::map<CdtPlus::Vertex_handle, int> index;
  for (auto v : cdt.finite_vertex_handles()) {
    index.emplace(v, static_cast<int>(out.points.size()));
    out.points.emplace_back(v->point().x(), v->point().y());
  }
  for (auto f : cdt.finite_face_handles())
    out.triangles.push_back({index.at(f->vertex(0)), index.at(f->vertex(1)), index.at(f->vertex(2))});
  for (const auto& cid : constraints) {
    std::vector<int> chain;
    for (auto v = cdt.vertices_in_constraint_begin(cid); v != cdt.vertices_in_constraint_end(cid); ++v)
      chain.push_back(index.at(*v));
    out.edge_chains.push_back(std::move(chain));
  }
  for (auto v : vertex_handles) out.vertex_points.push_back(index.at(v));
  return out;
}

/// Each contour's chain runs between its own vertices, and no point of one contour's interior is
/// on another contour (samples of two contours closer than rounding merge into one point).
void check_chains_are_disjoint(const LabeledDrawing& d, const PlanarTriangulation& t) {
  std::vector<int> owner(t.points.size(), -1);
  for (int v : t.vertex_points) owner[static_cast<std::size_t>(v)] = -2;
  for (std::size_t i = 0; i < t.edge_chains.size(); ++i) {
    const std::vector<int>& c = t.edge_chains[i];
    int bad = -1;
    if (c.front() != t.vertex_points[static_cast<std::size_t>(d.edges[i].from)]) bad = c.front();
    if (c.back() != t.vertex_points[static_cast<std::size_t>(d.edges[i].to)]) bad = c.back();
    for (std::size_t k = 1; bad < 0 && k + 1 < c.size(); ++k) {
      int& o = owner[static_cast<std::size_t>(c[k])];
      if (o != -1) bad = c[k];
      o = static_cast<int>(i);
    }
    if (bad >= 0) {
      const Eigen::Vector2d at = t.points[static_cast<std::size_t>(bad)];
      throw InvalidInput("triangulate_drawing: contour " + std::to_string(i) + " from " +
                         plane::describe(d.vertices[static_cast<std::size_t>(d.edges[i].from)].position) +
                         " crosses or touches another contour at " + plane::describe({at.x(), -at.y()}));
    }
  }
}

}  // namespace

Eigen::Vector2d to_plane(const Eigen::Vector2d& canvas_px) { return {canvas_px.x(), -canvas_px.y()}; }

// seed §3.5.2.
PlanarTriangulation triangulate_drawing(const LabeledDrawing& d, const PlanarTriangulationOptions& options) {
  check_drawing(d);
  const double spacing = options.spacing_px > 0 ? options.spacing_px : default_spacing(d, options);
  CdtPlus cdt;
  std::vector<CdtPlus::Vertex_handle> vertex_handles;
  for (const DrawingVertex& v : d.vertices) {
    const Eigen::Vector2d p = to_plane(v.position);
    vertex_handles.push_back(cdt.insert(Point(p.x(), p.y())));
  }
  std::vector<std::vector<Eigen::Vector2d>> lines;
  for (const DrawingEdge& e : d.edges) lines.push_back(resampled_edge(d, e, spacing));
  separate_cusp_branches(d, lines, spacing);
  std::vector<CdtPlus::Constraint_id> constraints;
  for (std::size_t i = 0; i < d.edges.size(); ++i) {
    std::vector<Point> q;
    for (const Eigen::Vector2d& p : lines[i]) q.emplace_back(p.x(), p.y());
    // With exact predicates CGAL splits crossing constraints at their intersection, which
    // check_chains_are_disjoint reports.
    constraints.push_back(cdt.insert_constraint(q.begin(), q.end()));
  }
  const double s = std::sin(options.min_angle_deg * M_PI / 180.0);
  // Without refining the contours: their samples stay exactly the drawing's (a Steiner point
  // constructed on a constraint in floating point falls beside it and leaves a sliver).
  // An empty list of seeds, given: CGAL's overload without seeds reads the mesher's seeds_mark
  // before setting it (CGAL 5.5, undefined behaviour UBSan reports); with no seeds the mark is not
  // used, so both mark the same faces: those inside the convex hull.
  const std::vector<Point> no_seeds;
  CGAL::refine_Delaunay_mesh_2_without_edge_refinement(cdt, no_seeds.begin(), no_seeds.end(),
                                                       Criteria(s * s, 1.25 * spacing), false);
  const auto rows = add_fold_rows(cdt, d, lines, spacing, options.fold_rows);
  clear_refinement_near_rows(cdt, rows, options.row_clearance * spacing);
  // A chord left after 4 rounds (between contours a pixel apart, or outside the drawing) is
  // harmless unless its two ends are glued into one vertex on two sheets; the surface's own check
  // catches that (contour_surface.h).
  for (int pass = 0; pass < 4 && split_chords(cdt) > 0; ++pass) {}
  PlanarTriangulation out = collect(cdt, constraints, vertex_handles);
  out.spacing_px = spacing;
  check_chains_are_disjoint(d, out);
  return out;
}

}  // namespace inkshape::core
