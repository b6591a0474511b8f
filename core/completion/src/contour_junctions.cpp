#include "inkshape/core/completion/contour_junctions.h"

#include <cmath>
#include <limits>
#include <string>

#include "inkshape/core/sketch/errors.h"
#include "inkshape/core/geometry/polyline.h"
#include "inkshape/core/geometry/plane.h"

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

}  // namespace

// seed §3.4.1-3.4.2.
ContourJunctions find_junctions(const Sketch& sketch, const JunctionOptions& o) {
  ContourJunctions out;
  for (std::size_t s = 0; s < sketch.strokes.size(); ++s) {
    std::vector<Eigen::Vector2d> raw;
    for (const StrokePoint& p : sketch.strokes[s].points) raw.emplace_back(p.x, p.y);
    ContourChain c;
    c.points = resample_polyline(raw, o.resample_px);
    if (!raw.empty() && c.points.size() >= 1 && (raw.back() - c.points.back()).norm() > 1e-9) c.points.push_back(raw.back());
    if (c.points.size() < 2) throw InvalidInput("strokes[" + std::to_string(s) + "]: fewer than 2 distinct points");
    c.strokes = {static_cast<int>(s)};
    out.chains.push_back(std::move(c));
  }
  // Glue regular pairs until none is left: end of chain i to start of chain j (i == j closes it).
  bool glued = true;
  while (glued) {
    glued = false;
    for (std::size_t i = 0; i < out.chains.size() && !glued; ++i) {
      if (out.chains[i].closed) continue;
      for (std::size_t j = 0; j < out.chains.size() && !glued; ++j) {
        if (out.chains[j].closed) continue;
        const auto& a = out.chains[i].points;
        const auto& b = out.chains[j].points;
        const Eigen::Vector2d gap = b.front() - a.back();
        const double d = gap.norm();
        if (d > o.regular_px) continue;
        bool regular = d <= o.same_point_px;
        if (!regular) {
          // Figure 3.10 (right): the joining vector against the two end segments.
          const Eigen::Vector2d before = a.back() - a[a.size() - 2], after = b[1] - b.front();
          regular = plane::angle_between(gap, before) < o.regular_angle && plane::angle_between(gap, after) < o.regular_angle;
        }
        if (!regular) continue;
        if (i == j) {
          if (a.size() < 3) continue;
          auto& pts = out.chains[i].points;
          if (d <= o.same_point_px) pts.pop_back();  // the last point repeats the first
          out.chains[i].closed = true;
        } else {
          ContourChain merged = out.chains[i];
          const auto& tail = out.chains[j].points;
          merged.points.insert(merged.points.end(), tail.begin() + (d <= o.same_point_px ? 1 : 0), tail.end());
          merged.strokes.insert(merged.strokes.end(), out.chains[j].strokes.begin(), out.chains[j].strokes.end());
          out.chains[i] = std::move(merged);
          out.chains.erase(out.chains.begin() + static_cast<std::ptrdiff_t>(j));
        }
        glued = true;
      }
    }
  }
  // Arc length at each point of each chain (one more entry for a closed chain's closing segment).
  std::vector<std::vector<double>> arc_at(out.chains.size());
  for (std::size_t k = 0; k < out.chains.size(); ++k) {
    const auto& q = out.chains[k].points;
    arc_at[k].assign(q.size() + 1, 0.0);
    for (std::size_t i = 1; i <= q.size(); ++i) arc_at[k][i] = arc_at[k][i - 1] + (q[i % q.size()] - q[i - 1]).norm();
  }
  // The remaining ends: tees where they touch a contour's interior, else cusps.
  for (std::size_t c = 0; c < out.chains.size(); ++c) {
    if (out.chains[c].closed) continue;
    for (const bool at_start : {true, false}) {
      const auto& pts = out.chains[c].points;
      ContourEndpoint e;
      e.chain = static_cast<int>(c);
      e.at_start = at_start;
      const Eigen::Vector2d end = at_start ? pts.front() : pts.back();
      e.position = end;
      const Eigen::Vector2d tangent = outward_tangent(pts, at_start, o.resample_px);
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < out.chains.size(); ++k) {
        const auto& q = out.chains[k].points;
        const std::size_t segments = out.chains[k].closed ? q.size() : q.size() - 1;
        for (std::size_t i = 0; i < segments; ++i) {
          // Distances from the stroke's own end, not from a point it was snapped to so far.
          const Eigen::Vector2d& a = q[i], & b = q[(i + 1) % q.size()];
          const double t = plane::segment_parameter(a, b, end);
          const Eigen::Vector2d x = a + t * (b - a);
          const double dist = (x - end).norm();
          if (dist > o.tee_px || dist >= best) continue;
          if (k == c) {
            // Along its own chain, the interior starts 3 tee_px of arc length from the endpoint.
            const std::vector<double>& arc = arc_at[k];
            const double s_here = arc[i] + t * (arc[i + 1] - arc[i]);
            const double from_end = at_start ? s_here : arc[q.size() - 1] - s_here;
            if (from_end < 3.0 * o.tee_px) continue;
          }
          best = dist;
          e.kind = EndpointKind::tee;
          e.touched_chain = static_cast<int>(k);
          e.touched_segment = i;
          e.position = x;  // snapped onto the contour it ends on
        }
      }
      // Figure 3.11: tees (and regular points) continue along the tangent, cusps turn back.
      e.direction = e.kind == EndpointKind::tee ? tangent : Eigen::Vector2d(-tangent);
      out.endpoints.push_back(e);
    }
  }
  return out;
}

}  // namespace inkshape::core
