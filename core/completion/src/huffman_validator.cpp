#include "inkshape/core/completion/huffman_validator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "inkshape/core/geometry/plane.h"

namespace inkshape::core {

namespace {

double length_of(const DrawingEdge& e) {
  double total = 0;
  for (std::size_t i = 1; i < e.points.size(); ++i) total += (e.points[i] - e.points[i - 1]).norm();
  return total;
}

// The point `want` along the edge from the given end (its far end when it is shorter).
Eigen::Vector2d point_along(const DrawingEdge& e, bool from_start, double want) {
  const auto& p = e.points;
  double s = 0;
  for (std::size_t k = 1; k < p.size(); ++k) {
    const std::size_t i = from_start ? k : p.size() - 1 - k;
    const std::size_t prev = from_start ? k - 1 : p.size() - k;
    const double l = (p[i] - p[prev]).norm();
    if (s + l >= want && l > 0) return p[prev] + (want - s) / l * (p[i] - p[prev]);
    s += l;
  }
  return from_start ? p.back() : p.front();
}

// A point on the edge about a quarter of its length (at most 20 px) from the given end: where its
// side of a junction is judged.
Eigen::Vector2d branch_point(const DrawingEdge& e, bool from_start) {
  return point_along(e, from_start, std::min(0.25 * length_of(e), 20.0));
}

// Direction of travel along the edge where it leaves its start (or arrives at its end).
Eigen::Vector2d end_direction(const DrawingEdge& e, bool at_start) {
  const Eigen::Vector2d d = at_start ? Eigen::Vector2d(branch_point(e, true) - e.points.front())
                                     : Eigen::Vector2d(e.points.back() - branch_point(e, false));
  return d.normalized();
}

// Distance from p to the edge's polyline.
double distance_to(const DrawingEdge& e, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < e.points.size(); ++i) {
    const Eigen::Vector2d &a = e.points[i - 1], &b = e.points[i];
    best = std::min(best, (a + plane::segment_parameter(a, b, p) * (b - a) - p).norm());
  }
  return best;
}

}  // namespace

int sheets_at(const LabeledDrawing& d, const Eigen::Vector2d& p) {
  double angle = 0;
  for (const DrawingEdge& e : d.edges)
    for (std::size_t i = 1; i < e.points.size(); ++i) {
      const Eigen::Vector2d a = e.points[i - 1] - p, b = e.points[i] - p;
      angle += std::atan2(plane::cross(a, b), a.dot(b));
    }
  // Numerically clockwise in canvas coordinates (y down) is counter-clockwise to the user.
  return -2 * static_cast<int>(std::lround(angle / (2.0 * std::numbers::pi)));
}

namespace {

using Violations = std::vector<std::string>;

/// The edges arriving at and leaving each vertex. Checks that every edge is well formed and
/// continues into the next one (a closed contour) and that visible edges carry label 0 and
/// hidden ones a label of at least 1. False when the drawing is too broken to check further.
struct Incidence {
  std::vector<std::vector<int>> in, out;
};
bool incidence(const LabeledDrawing& d, Incidence& inc, Violations& out) {
  const std::size_t nv = d.vertices.size(), ne = d.edges.size();
  inc.in.assign(nv, {});
  inc.out.assign(nv, {});
  for (std::size_t k = 0; k < ne; ++k) {
    const DrawingEdge& e = d.edges[k];
    if (e.from < 0 || e.to < 0 || static_cast<std::size_t>(e.from) >= nv || static_cast<std::size_t>(e.to) >= nv ||
        e.points.size() < 2) {
      out.push_back("edge " + std::to_string(k) + " is malformed");
      return false;
    }
    if (e.next < 0 || static_cast<std::size_t>(e.next) >= ne ||
        d.edges[static_cast<std::size_t>(e.next)].from != e.to) {
      out.push_back("edge " + std::to_string(k) + " does not continue into an edge at its end: the contour is open");
      return false;
    }
    inc.in[static_cast<std::size_t>(e.to)].push_back(static_cast<int>(k));
    inc.out[static_cast<std::size_t>(e.from)].push_back(static_cast<int>(k));
    if (e.hidden ? e.label < 1 : e.label != 0)
      out.push_back("edge " + std::to_string(k) + (e.hidden ? " is hidden with label " : " is visible with label ") +
                    std::to_string(e.label));
  }
  return true;
}

/// Huffman's cusp rule (seed Figure 3.1): one arriving and one leaving branch whose labels differ
/// by 1, a visible cusp with exactly one visible branch, and the leaving branch on the left of
/// the arriving one (the wedge has two more sheets).
void check_cusp(const LabeledDrawing& d, const DrawingVertex& x, int arriving_edge, int leaving_edge, Violations& out) {
  const std::string where = plane::describe(x.position);
  const DrawingEdge& a = d.edges[static_cast<std::size_t>(arriving_edge)];
  const DrawingEdge& b = d.edges[static_cast<std::size_t>(leaving_edge)];
  if (std::abs(a.label - b.label) != 1)
    out.push_back("cusp at " + where + ": branch labels " + std::to_string(a.label) + " and " +
                  std::to_string(b.label) + " differ by other than 1");
  if ((x.kind == VertexKind::visible_cusp) != (a.hidden != b.hidden))
    out.push_back("cusp at " + where +
                  (x.kind == VertexKind::visible_cusp ? ": a visible cusp needs one visible branch"
                                                      : ": a hidden cusp has a visible branch"));
  // The two compared at the same distance from the cusp, since both may curve the same way, and a
  // quarter of the shorter branch out: branches leave a cusp tangent, so nearer in they are
  // closer together than their sampling is fine.
  const double along = 0.25 * std::min(length_of(a), length_of(b));
  const Eigen::Vector2d arriving = point_along(a, false, along), leaving = point_along(b, true, along);
  if (plane::user_left(x.position - arriving).dot(leaving - arriving) <= 0)
    out.push_back("cusp at " + where + ": the leaving branch lies on the right of the arriving one");
}

/// Huffman's T-junction rule (seed Figure 3.1): of the two contours through the T, the occluding
/// one keeps its label a; the occluded one passes it with b on its right and b + 2 on its left
/// (surface) side, and a <= b.
void check_tee(const LabeledDrawing& d, const DrawingVertex& x, const std::vector<int>& arriving, Violations& out) {
  const std::string where = plane::describe(x.position);
  struct Through {
    const DrawingEdge* in;
    const DrawingEdge* out;
  };
  std::vector<Through> t;
  for (int k : arriving)
    t.push_back({&d.edges[static_cast<std::size_t>(k)],
                 &d.edges[static_cast<std::size_t>(d.edges[static_cast<std::size_t>(k)].next)]});
  const bool keeps0 = t[0].in->label == t[0].out->label, keeps1 = t[1].in->label == t[1].out->label;
  if (keeps0 == keeps1) {
    out.push_back("T-junction at " + where + ": exactly one contour must keep its label (the occluding one)");
    return;
  }
  const Through& front = keeps0 ? t[0] : t[1];
  const Through& back = keeps0 ? t[1] : t[0];
  const int a = front.in->label;
  const Eigen::Vector2d left = plane::user_left(end_direction(*front.out, true) + end_direction(*front.in, false));
  const bool in_left = left.dot(branch_point(*back.in, false) - x.position) > 0;
  const bool out_left = left.dot(branch_point(*back.out, true) - x.position) > 0;
  if (in_left == out_left) {
    out.push_back("T-junction at " + where + ": the occluded contour does not pass the occluding one");
    return;
  }
  const DrawingEdge& on_left = in_left ? *back.in : *back.out;
  const DrawingEdge& on_right = in_left ? *back.out : *back.in;
  if (on_left.label != on_right.label + 2)
    out.push_back("T-junction at " + where + ": the occluded contour has " + std::to_string(on_right.label) +
                  " on the right and " + std::to_string(on_left.label) +
                  " on the left (surface) side of the occluding one, not b and b + 2");
  if (a > on_right.label)
    out.push_back("T-junction at " + where + ": the occluding contour (label " + std::to_string(a) +
                  ") is behind the occluded one (" + std::to_string(on_right.label) + ")");
}

/// The junction rules at every vertex: as many contours arrive as leave, cusps and tees as above.
void check_vertices(const LabeledDrawing& d, const Incidence& inc, Violations& out) {
  for (std::size_t v = 0; v < d.vertices.size(); ++v) {
    const DrawingVertex& x = d.vertices[v];
    const std::string where = plane::describe(x.position);
    const std::size_t n = inc.in[v].size();
    if (n != inc.out[v].size()) {
      out.push_back("vertex at " + where + ": " + std::to_string(n) + " contours arrive, " +
                    std::to_string(inc.out[v].size()) + " leave");
    } else if (x.kind == VertexKind::visible_cusp || x.kind == VertexKind::hidden_cusp) {
      if (n != 1)
        out.push_back("cusp at " + where + " joins " + std::to_string(n) + " contours");
      else
        check_cusp(d, x, inc.in[v][0], inc.out[v][0], out);
    } else if (x.kind == VertexKind::tee) {
      if (n != 2)
        out.push_back("T-junction at " + where + " joins " + std::to_string(n) + " contours, not 2");
      else
        check_tee(d, x, inc.in[v], out);
    }
  }
}

/// The point of edge k clearest of every other edge (near a cusp the branches are tangent and a
/// fixed offset could land beyond the other branch), its distance to them and the edge's
/// surface-side normal there; clearance < 0 for an edge of zero length.
struct ClearPoint {
  double clearance = -1;
  Eigen::Vector2d mid = Eigen::Vector2d::Zero(), normal = Eigen::Vector2d::Zero();
};
ClearPoint clearest_point(const LabeledDrawing& d, std::size_t k) {
  const DrawingEdge& e = d.edges[k];
  ClearPoint best;
  for (std::size_t i = 1; i < e.points.size(); ++i) {
    const Eigen::Vector2d a = e.points[i - 1], b = e.points[i];
    if ((b - a).norm() == 0) continue;
    const Eigen::Vector2d m = 0.5 * (a + b);
    double c = std::numeric_limits<double>::infinity();
    for (std::size_t o = 0; o < d.edges.size(); ++o)
      if (o != k) c = std::min(c, distance_to(d.edges[o], m));
    if (c > best.clearance) best = {c, m, plane::user_left(b - a)};
  }
  return best;
}

/// Counting (docs/contour_labels.md §1.2): the surface side of every edge has two more sheets than the other,
/// and an edge's label is at most the sheets in front of it.
void check_sheet_counts(const LabeledDrawing& d, Violations& out) {
  for (std::size_t k = 0; k < d.edges.size(); ++k) {
    const ClearPoint c = clearest_point(d, k);
    if (c.clearance < 0) continue;
    const double offset = std::clamp(0.5 * c.clearance, 0.05, 0.75);
    const int left = sheets_at(d, c.mid + offset * c.normal), right = sheets_at(d, c.mid - offset * c.normal);
    const std::string near = "edge " + std::to_string(k) + " near " + plane::describe(c.mid);
    if (right < 0 || left < 0)
      out.push_back(near + ": a region with " + std::to_string(std::min(left, right)) + " sheets");
    else if (left != right + 2)
      out.push_back(near + ": " + std::to_string(left) + " sheets on its left, " + std::to_string(right) +
                    " on its right (the surface side has two more)");
    else if (d.edges[k].label > right)
      out.push_back(near + ": label " + std::to_string(d.edges[k].label) + " but only " + std::to_string(right) +
                    " sheets beside it");
  }
}

/// Cusps on every closed contour come in pairs.
void check_cusp_parity(const LabeledDrawing& d, Violations& out) {
  std::vector<char> seen(d.edges.size(), 0);
  for (std::size_t k = 0; k < d.edges.size(); ++k) {
    if (seen[k]) continue;
    int cusps = 0;
    for (std::size_t e = k; !seen[e]; e = static_cast<std::size_t>(d.edges[e].next)) {
      seen[e] = 1;
      const VertexKind kind = d.vertices[static_cast<std::size_t>(d.edges[e].to)].kind;
      cusps += kind == VertexKind::visible_cusp || kind == VertexKind::hidden_cusp;
    }
    if (cusps % 2 != 0)
      out.push_back("a closed contour through " + plane::describe(d.edges[k].points.front()) + " has " +
                    std::to_string(cusps) + " cusps (odd)");
  }
}

}  // namespace

// seed Figure 3.1; docs/contour_labels.md.
std::vector<std::string> huffman_violations(const LabeledDrawing& d) {
  Violations out;
  Incidence inc;
  if (!incidence(d, inc, out)) return out;
  check_vertices(d, inc, out);
  check_sheet_counts(d, out);
  check_cusp_parity(d, out);
  return out;
}

}  // namespace inkshape::core
