#include "inkshape/core/completion/hidden_contour.h"

#include <cmath>
#include <optional>

#include "inkshape/core/geometry/plane.h"
#include "inkshape/core/sketch/errors.h"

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

// The point of a cusp's visible branch level with `probe` along the cusp's direction (the branch
// leaves the cusp along it): where the branch first comes level, which jitter at its very end does
// not stop; on the tangent line when it never does.
Eigen::Vector2d abreast(const ContourChain& chain, const ContourEndpoint& e, const Eigen::Vector2d& probe) {
  const auto& q = chain.points;
  const double s = (probe - e.position).dot(e.direction);
  Eigen::Vector2d prev = e.position;
  double prev_s = 0;
  for (std::size_t k = 1; k < q.size(); ++k) {
    const Eigen::Vector2d& p = e.at_start ? q[k] : q[q.size() - 1 - k];
    const double ps = (p - e.position).dot(e.direction);
    if (prev_s < s && ps >= s) return prev + (s - prev_s) / (ps - prev_s) * (p - prev);
    prev = p;
    prev_s = ps;
  }
  return e.position + s * e.direction;
}

// Rules 1-3 at one endpoint of the contour; `from_start` when the contour leaves this endpoint.
PairRule check_endpoint(const ContourJunctions& j, const ContourEndpoint& e, const CubicBezier& piece,
                        bool from_start) {
  const Eigen::Vector2d probe = rule_probe(piece, from_start);
  if (e.kind == EndpointKind::tee) {
    // Rule 1: the hidden contour continues on the occluding contour's surface side (its left):
    // the stem's visible part is in front of the fold, the hidden part behind it (docs/contour_labels.md §2.3).
    const auto& q = j.chains[static_cast<std::size_t>(e.touched_chain)].points;
    const Eigen::Vector2d along = q[(e.touched_segment + 1) % q.size()] - q[e.touched_segment];
    return plane::user_left(along).dot(probe - e.position) >= 0 ? PairRule::ok : PairRule::rule1_tee_side;
  }
  // Rule 2: at a cusp the branch that leaves lies on the left of the one that arrives (the wedge
  // between them has two more sheets, docs/contour_labels.md §1.5). A chain that ends at the cusp arrives
  // along -direction, so the hidden branch lies on the user's right of `direction`; a chain that
  // starts there leaves along `direction` and the hidden branch arrives on its left.
  return cusp_branch_rule(e.position, e.direction, e.at_start ? BranchSide::left : BranchSide::right, probe,
                          abreast(j.chains[static_cast<std::size_t>(e.chain)], e, probe));
}

bool near_any(const Eigen::Vector2d& x, std::initializer_list<Eigen::Vector2d> points, double r) {
  for (const auto& p : points)
    if ((x - p).norm() < r) return true;
  return false;
}

/// The hidden contour from `from` to `to`, leaving and arriving along the given directions: one
/// curve, or two through the table's hidden cusp for a tee and a cusp (Figure 3.13), that cusp moved
/// the fraction `pull` of the way to the pair's midpoint.
HiddenContour shaped_contour(const ContourEndpoint& from, const Eigen::Vector2d& from_dir, const ContourEndpoint& to,
                             const Eigen::Vector2d& to_dir, const HiddenCuspTable& table, const HiddenContourOptions& o,
                             double pull = 0) {
  HiddenContour h;
  const bool tee_from = from.kind == EndpointKind::tee, tee_to = to.kind == EndpointKind::tee;
  if (tee_from == tee_to) {
    h.pieces = {completion_curve(from.position, from_dir, to.position, to_dir)};
    h.labels = {tee_from ? 2 : 1};
    h.energy = completion_energy(from.position, from_dir, to.position, to_dir, o.energy);
    return h;
  }
  // Figure 3.13: through a hidden cusp where the walks from both ends meet with the same heading.
  const ContourEndpoint& tee = tee_from ? from : to;
  const ContourEndpoint& cusp = tee_from ? to : from;
  const Eigen::Vector2d& tee_dir = tee_from ? from_dir : to_dir;
  const Eigen::Vector2d& cusp_dir = tee_from ? to_dir : from_dir;
  // Rule 2 puts the hidden branch on the surface side: the left of a chain that starts at the cusp.
  HiddenCusp hc = table.locate(tee.position, tee_dir, cusp.position, cusp_dir,
                               cusp.at_start ? BranchSide::left : BranchSide::right);
  hc.position += pull * (0.5 * (tee.position + cusp.position) - hc.position);
  h.hidden_cusp = hc;
  // Both branches arrive at the hidden cusp heading hc.direction; the contour reverses there.
  h.pieces = {completion_curve(from.position, from_dir, hc.position, -hc.direction),
              completion_curve(hc.position, -hc.direction, to.position, to_dir)};
  h.labels = tee_from ? std::vector<int>{2, 1} : std::vector<int>{1, 2};
  // E_curve of the union (§3.4.3) without the cusp's reversal, which is not a bend.
  CurveMeasure m1 = measure_curve(h.pieces[0].sample(o.energy.samples), o.energy);
  CurveMeasure m2 = measure_curve(h.pieces[1].sample(o.energy.samples), o.energy);
  h.energy = std::exp(m1.length + m2.length) * (m1.turning + m2.turning) +
             endpoint_energy(from_dir, -hc.direction, o.energy) + endpoint_energy(-hc.direction, to_dir, o.energy);
  return h;
}

Eigen::Vector2d rotated(const Eigen::Vector2d& d, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * d.x() - s * d.y(), s * d.x() + c * d.y()};
}

/// The least-energy contour that passes the rules with each end's direction turned by up to
/// `direction_tolerance`, and a hidden cusp pulled up to 30 % of the way to the pair's midpoint
/// (docs/contour_labels.md §3.4), if there is one.
std::optional<HiddenContour> tolerant_contour(const ContourJunctions& j, int a, int b, const HiddenCuspTable& table,
                                              const HiddenContourOptions& o) {
  const ContourEndpoint& from = j.endpoints[static_cast<std::size_t>(a)];
  const ContourEndpoint& to = j.endpoints[static_cast<std::size_t>(b)];
  std::optional<HiddenContour> best;
  const double t = o.direction_tolerance;
  const bool through_cusp = (from.kind == EndpointKind::tee) != (to.kind == EndpointKind::tee);
  for (double pull : {0.0, 0.15, 0.3})
    for (double da : {0.0, -t / 2, t / 2, -t, t})
      for (double db : {0.0, -t / 2, t / 2, -t, t}) {
        if ((da == 0 && db == 0 && pull == 0) || (pull > 0 && !through_cusp)) continue;
        HiddenContour h =
            shaped_contour(from, rotated(from.direction, da), to, rotated(to.direction, db), table, o, pull);
        h.from = a;
        h.to = b;
        if (check_hidden_contour(j, h, o) == PairRule::ok && (!best || h.energy < best->energy)) best = std::move(h);
      }
  return best;
}

}  // namespace

// seed §3.4.3: pairwise completion and its consistency checks.
PairCompletion complete_pair(const ContourJunctions& j, int a, int b, const HiddenCuspTable& table,
                             const HiddenContourOptions& o) {
  if (a < 0 || b < 0 || a == b || static_cast<std::size_t>(a) >= j.endpoints.size() ||
      static_cast<std::size_t>(b) >= j.endpoints.size())
    throw InvalidInput("complete_pair: bad endpoint indices");
  PairCompletion out;
  // Orient: the contour leaves the endpoint where a visible chain ends.
  if (j.endpoints[static_cast<std::size_t>(a)].at_start) std::swap(a, b);
  const ContourEndpoint& from = j.endpoints[static_cast<std::size_t>(a)];
  const ContourEndpoint& to = j.endpoints[static_cast<std::size_t>(b)];
  out.contour.from = a;
  out.contour.to = b;
  if (from.at_start || !to.at_start) {
    out.rule = PairRule::orientation;
    return out;
  }
  out.contour = shaped_contour(from, from.direction, to, to.direction, table, o);
  out.contour.from = a;
  out.contour.to = b;
  out.rule = check_hidden_contour(j, out.contour, o);
  const bool shape_rule = out.rule == PairRule::rule2_cusp_side || out.rule == PairRule::rule3_cusp_direction ||
                          out.rule == PairRule::rule4_crosses_visible;
  if (shape_rule && o.direction_tolerance > 0)
    if (auto h = tolerant_contour(j, a, b, table, o)) {
      out.contour = std::move(*h);
      out.rule = PairRule::ok;
    }
  return out;
}

// seed §3.4.3, Rules 1-4 on a contour as it is (after completion, or with a control point moved, §3.8).
PairRule check_hidden_contour(const ContourJunctions& j, const HiddenContour& h, const HiddenContourOptions& o) {
  const ContourEndpoint& from = j.endpoints.at(static_cast<std::size_t>(h.from));
  const ContourEndpoint& to = j.endpoints.at(static_cast<std::size_t>(h.to));
  if (PairRule r = check_endpoint(j, from, h.pieces.front(), true); r != PairRule::ok) return r;
  if (PairRule r = check_endpoint(j, to, h.pieces.back(), false); r != PairRule::ok) return r;
  // Rule 4: no crossing with a visible contour away from the contour's own ends. At a cusp the
  // hidden branch is tangent to the visible one and runs within a pixel of it for a while, which
  // the polylines see as crossings: up to the probe point, where Rule 2 has checked the side, they
  // do not count against the cusp's own branch.
  const auto hugging = [&](const ContourEndpoint& e, const CubicBezier& piece, bool at_start) {
    return e.kind == EndpointKind::cusp ? (rule_probe(piece, at_start) - e.position).norm() : 0.0;
  };
  const double hug_from = hugging(from, h.pieces.front(), true), hug_to = hugging(to, h.pieces.back(), false);
  const std::vector<Eigen::Vector2d> line = h.polyline(o.samples_per_piece);
  for (std::size_t k = 0; k < j.chains.size(); ++k) {
    const ContourChain& c = j.chains[k];
    std::vector<Eigen::Vector2d> q = c.points;
    if (c.closed) q.push_back(q.front());
    const int chain = static_cast<int>(k);
    for (const Eigen::Vector2d& x : plane::polyline_crossings(line, q)) {
      if (near_any(x, {from.position, to.position}, o.endpoint_clearance_px)) continue;
      if (chain == from.chain && (x - from.position).norm() < hug_from) continue;
      if (chain == to.chain && (x - to.position).norm() < hug_to) continue;
      return PairRule::rule4_crosses_visible;
    }
  }
  return PairRule::ok;
}

Eigen::Vector2d rule_probe(const CubicBezier& piece, bool at_start) { return piece.at(at_start ? 0.25 : 0.75); }

PairRule cusp_branch_rule(const Eigen::Vector2d& cusp, const Eigen::Vector2d& direction, BranchSide side,
                          const Eigen::Vector2d& probe, const Eigen::Vector2d& abreast, double margin) {
  const Eigen::Vector2d b = probe - cusp;
  const double left = plane::user_left(direction).dot(probe - abreast);
  if ((side == BranchSide::left ? left : -left) < margin) return PairRule::rule2_cusp_side;
  // Rule 3: the hidden branch heads back along the visible one, not past the cusp's tip.
  if (direction.dot(b) < 0) return PairRule::rule3_cusp_direction;
  return PairRule::ok;
}

bool hidden_contours_cross(const HiddenContour& a, const HiddenContour& b, const ContourJunctions& j,
                           const HiddenContourOptions& o) {
  const auto pos = [&](int e) { return j.endpoints[static_cast<std::size_t>(e)].position; };
  for (const Eigen::Vector2d& x :
       plane::polyline_crossings(a.polyline(o.samples_per_piece), b.polyline(o.samples_per_piece))) {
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
