#include "inkshape/core/hidden_contour.h"

#include <cmath>

#include "inkshape/core/errors.h"
#include "plane_geometry.h"

namespace inkshape::core {

std::string pair_rule_name(PairRule rule) {
  switch (rule) {
    case PairRule::ok: return "ok";
    case PairRule::orientation: return "orientation (a hidden contour runs from a contour's end to a contour's start)";
    case PairRule::rule1_tee_side: return "rule 1 (tee: the hidden contour goes behind the occluding contour)";
    case PairRule::rule2_cusp_side: return "rule 2 (cusp: the hidden branch lies on the surface side)";
    case PairRule::rule3_cusp_direction: return "rule 3 (cusp: the hidden branch turns back along the visible one)";
    case PairRule::rule4_crosses_visible: return "rule 4 (crosses a visible contour)";
    case PairRule::rule5_crosses_hidden: return "rule 5 (crosses another hidden contour)";
  }
  return "?";
}

std::vector<Eigen::Vector2d> HiddenContour::polyline(int samples_per_piece) const {
  std::vector<Eigen::Vector2d> out;
  for (const CubicBezier& p : pieces) {
    const auto s = p.sample(samples_per_piece);
    out.insert(out.end(), s.begin() + (out.empty() ? 0 : 1), s.end());
  }
  return out;
}

namespace {

// The point of a piece a quarter of the way from the given end: far enough from the endpoint to
// show which side the piece bends to, near enough to be about that endpoint (our choice for the
// seed's "Bezier point closest to" the endpoint, Figure 3.16).
Eigen::Vector2d probe_point(const CubicBezier& piece, bool from_start) { return piece.at(from_start ? 0.25 : 0.75); }

// Rules 1-3 at one endpoint of the contour; `from_start` when the contour leaves this endpoint.
PairRule check_endpoint(const ContourJunctions& j, const ContourEndpoint& e, const CubicBezier& piece, bool from_start) {
  const Eigen::Vector2d b = probe_point(piece, from_start) - e.position;
  if (e.kind == EndpointKind::tee) {
    // Rule 1: the hidden contour continues on the occluding contour's surface side (its left):
    // the stem's visible part is in front of the fold, the hidden part behind it (ALGORITHMS §2.3).
    const auto& q = j.chains[static_cast<std::size_t>(e.touched_chain)].points;
    const Eigen::Vector2d along = q[(e.touched_segment + 1) % q.size()] - q[e.touched_segment];
    return plane::user_left(along).dot(b) >= 0 ? PairRule::ok : PairRule::rule1_tee_side;
  }
  // Rule 2: at a cusp the branch that leaves lies on the left of the one that arrives (the wedge
  // between them has two more sheets, ALGORITHMS §1.5). A chain that ends at the cusp arrives
  // along -direction, so the hidden branch lies on the user's right of `direction`; a chain that
  // starts there leaves along `direction` and the hidden branch arrives on its left.
  const double side = plane::user_left(e.direction).dot(b);
  if (e.at_start ? side < 0 : side > 0) return PairRule::rule2_cusp_side;
  // Rule 3: the hidden branch heads back along the visible one, not past the cusp's tip.
  if (e.direction.dot(b) < 0) return PairRule::rule3_cusp_direction;
  return PairRule::ok;
}

bool near_any(const Eigen::Vector2d& x, std::initializer_list<Eigen::Vector2d> points, double r) {
  for (const auto& p : points)
    if ((x - p).norm() < r) return true;
  return false;
}

}  // namespace

// seed §3.4.3: pairwise completion and its consistency checks.
PairCompletion complete_pair(const ContourJunctions& j, int a, int b, const HiddenCuspTable& table, const HiddenContourOptions& o) {
  if (a < 0 || b < 0 || a == b || static_cast<std::size_t>(a) >= j.endpoints.size() || static_cast<std::size_t>(b) >= j.endpoints.size())
    throw InvalidInput("complete_pair: bad endpoint indices");
  PairCompletion out;
  // Orient: the contour leaves the endpoint where a visible chain ends.
  if (j.endpoints[static_cast<std::size_t>(a)].at_start) std::swap(a, b);
  const ContourEndpoint& from = j.endpoints[static_cast<std::size_t>(a)];
  const ContourEndpoint& to = j.endpoints[static_cast<std::size_t>(b)];
  HiddenContour& h = out.contour;
  h.from = a;
  h.to = b;
  if (from.at_start || !to.at_start) {
    out.rule = PairRule::orientation;
    return out;
  }
  const bool tee_from = from.kind == EndpointKind::tee, tee_to = to.kind == EndpointKind::tee;
  if (tee_from == tee_to) {
    h.pieces = {completion_curve(from.position, from.direction, to.position, to.direction)};
    h.labels = {tee_from ? 2 : 1};
    h.energy = completion_energy(from.position, from.direction, to.position, to.direction, o.energy);
  } else {
    // Figure 3.13: through a hidden cusp where the walks from both ends meet with the same heading.
    const ContourEndpoint& tee = tee_from ? from : to;
    const ContourEndpoint& cusp = tee_from ? to : from;
    const HiddenCusp hc = table.locate(tee.position, tee.direction, cusp.position, cusp.direction);
    h.hidden_cusp = hc;
    // Both branches arrive at the hidden cusp heading hc.direction; the contour reverses there.
    h.pieces = {completion_curve(from.position, from.direction, hc.position, -hc.direction),
                completion_curve(hc.position, -hc.direction, to.position, to.direction)};
    h.labels = tee_from ? std::vector<int>{2, 1} : std::vector<int>{1, 2};
    // E_curve of the union (§3.4.3) without the cusp's reversal, which is not a bend.
    CurveMeasure m1 = measure_curve(h.pieces[0].sample(o.energy.samples), o.energy);
    CurveMeasure m2 = measure_curve(h.pieces[1].sample(o.energy.samples), o.energy);
    h.energy = std::exp(m1.length + m2.length) * (m1.turning + m2.turning) +
               endpoint_energy(from.direction, -hc.direction, o.energy) + endpoint_energy(-hc.direction, to.direction, o.energy);
  }
  if (PairRule r = check_endpoint(j, from, h.pieces.front(), true); r != PairRule::ok) {
    out.rule = r;
    return out;
  }
  if (PairRule r = check_endpoint(j, to, h.pieces.back(), false); r != PairRule::ok) {
    out.rule = r;
    return out;
  }
  // Rule 4: no crossing with a visible contour away from the contour's own ends.
  const std::vector<Eigen::Vector2d> line = h.polyline(o.samples_per_piece);
  for (const ContourChain& c : j.chains) {
    std::vector<Eigen::Vector2d> q = c.points;
    if (c.closed) q.push_back(q.front());
    for (const Eigen::Vector2d& x : plane::polyline_crossings(line, q))
      if (!near_any(x, {from.position, to.position}, o.endpoint_clearance_px)) {
        out.rule = PairRule::rule4_crosses_visible;
        return out;
      }
  }
  return out;
}

bool hidden_contours_cross(const HiddenContour& a, const HiddenContour& b, const ContourJunctions& j, const HiddenContourOptions& o) {
  const auto pos = [&](int e) { return j.endpoints[static_cast<std::size_t>(e)].position; };
  for (const Eigen::Vector2d& x : plane::polyline_crossings(a.polyline(o.samples_per_piece), b.polyline(o.samples_per_piece))) {
    // Away from endpoints the two share (the same point of the drawing).
    bool shared = false;
    for (int ea : {a.from, a.to})
      for (int eb : {b.from, b.to})
        if ((pos(ea) - pos(eb)).norm() < 1.0 && (x - pos(ea)).norm() < o.endpoint_clearance_px) shared = true;
    if (!shared) return true;
  }
  return false;
}

}  // namespace inkshape::core
