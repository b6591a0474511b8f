#include "inkshape/core/completion/contour_junctions.h"

#include <cmath>
#include <limits>
#include <string>

#include "inkshape/core/geometry/plane.h"
#include "inkshape/core/geometry/polyline.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

std::size_t ContourJunctions::tees() const {
  std::size_t n = 0;
  for (const auto& e : endpoints) n += e.kind == EndpointKind::tee;
  return n;
}
std::size_t ContourJunctions::cusps() const { return endpoints.size() - tees(); }

namespace {

// The unit tangent at a chain's end, pointing out of the chain (away from its interior): the chord
// from the first point at least `chord` back, so that a last sample close to the end (the raw end
// point kept after resampling, pen jitter) does not turn it.
Eigen::Vector2d outward_tangent(const std::vector<Eigen::Vector2d>& p, bool at_start, double chord) {
  const std::size_t n = p.size();
  const Eigen::Vector2d& end = at_start ? p[0] : p[n - 1];
  Eigen::Vector2d back = at_start ? p[1] : p[n - 2];
  for (std::size_t k = 1; k < n && (back - end).norm() < chord; ++k) back = at_start ? p[k] : p[n - 1 - k];
  return (end - back).normalized();
}

/// Each stroke as a resampled chain (seed §3.4.1), its raw end kept. Throws InvalidInput for a
/// stroke with fewer than 2 distinct points.
std::vector<ContourChain> stroke_chains(const Sketch& sketch, const JunctionOptions& o) {
  std::vector<ContourChain> chains;
  for (std::size_t s = 0; s < sketch.strokes.size(); ++s) {
    std::vector<Eigen::Vector2d> raw;
    for (const StrokePoint& p : sketch.strokes[s].points) raw.emplace_back(p.x, p.y);
    ContourChain c;
    c.points = resample_polyline(raw, o.resample_px);
    if (!raw.empty() && c.points.size() >= 1 && (raw.back() - c.points.back()).norm() > 1e-9)
      c.points.push_back(raw.back());
    if (c.points.size() < 2) throw InvalidInput("strokes[" + std::to_string(s) + "]: fewer than 2 distinct points");
    c.strokes = {static_cast<int>(s)};
    chains.push_back(std::move(c));
  }
  return chains;
}

/// Whether the end of chain a meets the start of chain b as a regular point (seed §3.4.2,
/// Figure 3.10 right: the joining vector against the two end segments), and how far apart.
bool regular_join(const ContourChain& a, const ContourChain& b, const JunctionOptions& o, double& d) {
  const Eigen::Vector2d gap = b.points.front() - a.points.back();
  d = gap.norm();
  if (d > o.regular_px) return false;
  if (d <= o.same_point_px) return true;
  const Eigen::Vector2d before = a.points.back() - a.points[a.points.size() - 2],
                        after = b.points[1] - b.points.front();
  return plane::angle_between(gap, before) < o.regular_angle && plane::angle_between(gap, after) < o.regular_angle;
}

/// Glues one regular pair, end of chain i to start of chain j (i == j closes it); false when
/// none is left.
bool glue_one(std::vector<ContourChain>& chains, const JunctionOptions& o) {
  for (std::size_t i = 0; i < chains.size(); ++i) {
    if (chains[i].closed) continue;
    for (std::size_t j = 0; j < chains.size(); ++j) {
      double d = 0;
      if (chains[j].closed || !regular_join(chains[i], chains[j], o, d)) continue;
      if (i == j) {
        if (chains[i].points.size() < 3) continue;
        if (d <= o.same_point_px) chains[i].points.pop_back();  // the last point repeats the first
        chains[i].closed = true;
        return true;
      }
      ContourChain merged = chains[i];
      const auto& tail = chains[j].points;
      merged.points.insert(merged.points.end(), tail.begin() + (d <= o.same_point_px ? 1 : 0), tail.end());
      merged.strokes.insert(merged.strokes.end(), chains[j].strokes.begin(), chains[j].strokes.end());
      chains[i] = std::move(merged);
      chains.erase(chains.begin() + static_cast<std::ptrdiff_t>(j));
      return true;
    }
  }
  return false;
}

/// Arc length at each point of a chain (one more entry for a closed chain's closing segment).
std::vector<double> arc_lengths(const std::vector<Eigen::Vector2d>& q) {
  std::vector<double> arc(q.size() + 1, 0.0);
  for (std::size_t i = 1; i <= q.size(); ++i) arc[i] = arc[i - 1] + (q[i % q.size()] - q[i - 1]).norm();
  return arc;
}

/// An open chain's end: a tee snapped onto the nearest contour interior within tee_px of the
/// stroke's own end (its own chain only 3 tee_px of arc length away), else a cusp (seed §3.4.2).
ContourEndpoint classify_end(const ContourJunctions& out, const std::vector<std::vector<double>>& arc_at, std::size_t c,
                             bool at_start, const JunctionOptions& o) {
  const auto& pts = out.chains[c].points;
  ContourEndpoint e;
  e.chain = static_cast<int>(c);
  e.at_start = at_start;
  const Eigen::Vector2d end = at_start ? pts.front() : pts.back();
  e.position = end;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < out.chains.size(); ++k) {
    const auto& q = out.chains[k].points;
    const std::size_t segments = out.chains[k].closed ? q.size() : q.size() - 1;
    for (std::size_t i = 0; i < segments; ++i) {
      // Distances from the stroke's own end, not from a point it was snapped to so far.
      const Eigen::Vector2d &a = q[i], &b = q[(i + 1) % q.size()];
      const double t = plane::segment_parameter(a, b, end);
      const Eigen::Vector2d x = a + t * (b - a);
      const double dist = (x - end).norm();
      if (dist > o.tee_px || dist >= best) continue;
      if (k == c) {
        const std::vector<double>& arc = arc_at[k];
        const double s_here = arc[i] + t * (arc[i + 1] - arc[i]);
        if ((at_start ? s_here : arc[q.size() - 1] - s_here) < 3.0 * o.tee_px) continue;
      }
      best = dist;
      e.kind = EndpointKind::tee;
      e.touched_chain = static_cast<int>(k);
      e.touched_segment = i;
      e.position = x;  // snapped onto the contour it ends on
    }
  }
  // Figure 3.11: tees (and regular points) continue along the tangent, cusps turn back.
  const Eigen::Vector2d tangent = outward_tangent(pts, at_start, o.resample_px);
  e.direction = e.kind == EndpointKind::tee ? tangent : Eigen::Vector2d(-tangent);
  return e;
}

}  // namespace

// seed §3.4.1-3.4.2.
ContourJunctions find_junctions(const Sketch& sketch, const JunctionOptions& o) {
  ContourJunctions out;
  out.chains = stroke_chains(sketch, o);
  while (glue_one(out.chains, o)) {}
  std::vector<std::vector<double>> arc_at;
  for (const ContourChain& c : out.chains) arc_at.push_back(arc_lengths(c.points));
  // The remaining ends: tees where they touch a contour's interior, else cusps.
  for (std::size_t c = 0; c < out.chains.size(); ++c) {
    if (out.chains[c].closed) continue;
    for (const bool at_start : {true, false}) out.endpoints.push_back(classify_end(out, arc_at, c, at_start, o));
  }
  return out;
}

}  // namespace inkshape::core
