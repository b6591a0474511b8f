#include "inkshape/core/completion/stroke_joins.h"

#include <cmath>
#include <limits>
#include <optional>

#include "inkshape/core/geometry/plane.h"

namespace inkshape::core {

namespace {

/// A place on a polyline: on segment [i, i + 1] at fraction u.
struct Cut {
  std::size_t i = 0;
  double u = 0;
};

/// A join of a's end to b's start (a == b: a loop): a kept up to its cut, b from its cut.
struct Candidate {
  std::size_t a = 0, b = 0;
  Cut tail, head;
  double cost = 0, gap = 0, trimmed = 0;
};

StrokePoint at(const std::vector<StrokePoint>& p, const Cut& c) { return lerp(p[c.i], p[c.i + 1], c.u); }

/// The arc length from the start of a polyline to a cut.
double arc_to(const std::vector<StrokePoint>& p, const Cut& c) {
  double s = 0;
  for (std::size_t k = 0; k < c.i; ++k) s += (position(p[k + 1]) - position(p[k])).norm();
  return s + c.u * (position(p[c.i + 1]) - position(p[c.i])).norm();
}

/// The nearest point to x on the segments between consecutive window points, and its distance.
std::pair<Cut, double> nearest_in(const std::vector<StrokePoint>& p, const std::vector<std::size_t>& window,
                                  const Eigen::Vector2d& x) {
  std::pair<Cut, double> best{{}, std::numeric_limits<double>::infinity()};
  for (std::size_t k = 1; k < window.size(); ++k) {
    const std::size_t i = std::min(window[k - 1], window[k]);
    const Eigen::Vector2d a = position(p[i]), b = position(p[i + 1]);
    const double u = plane::segment_parameter(a, b, x);
    if (const double d = (a + u * (b - a) - x).norm(); d < best.second) best = {{i, u}, d};
  }
  return best;
}

/// Where a's tail window crosses b's head window, if it does.
std::optional<std::pair<Cut, Cut>> window_crossing(const std::vector<StrokePoint>& a, const std::vector<std::size_t>& tail,
                                                   const std::vector<StrokePoint>& b, const std::vector<std::size_t>& head) {
  for (std::size_t k = 1; k < tail.size(); ++k)
    for (std::size_t l = 1; l < head.size(); ++l) {
      const std::size_t i = tail[k], j = head[l - 1];
      const Eigen::Vector2d a0 = position(a[i]), a1 = position(a[i + 1]), b0 = position(b[j]), b1 = position(b[j + 1]);
      if (const auto x = plane::segment_crossing(a0, a1, b0, b1))
        return std::pair{Cut{i, plane::segment_parameter(a0, a1, *x)}, Cut{j, plane::segment_parameter(b0, b1, *x)}};
    }
  return std::nullopt;
}

/// How a's end can meet b's start, if it can (see join_strokes).
std::optional<Candidate> candidate(const std::vector<CleanStroke>& s, std::size_t ia, std::size_t ib,
                                   const StrokeJoinOptions& o) {
  const auto& a = s[ia].points;
  const auto& b = s[ib].points;
  if (a.size() < 2 || b.size() < 2) return std::nullopt;
  const Eigen::Vector2d te = travel_direction(a, false, o.chord_px), ts = travel_direction(b, true, o.chord_px);
  if (plane::angle_between(te, ts) > o.max_turn) return std::nullopt;
  const double limit = ia == ib ? o.loop_gap_px : o.piece_gap_px;
  if (ia == ib && stroke_length(s[ia]) < std::max(o.min_loop_px, 2 * o.overlap_px + limit)) return std::nullopt;
  const std::vector<std::size_t> tail = end_window(a, false, o.overlap_px), head = end_window(b, true, o.overlap_px);
  Candidate c{ia, ib, {a.size() - 2, 1.0}, {0, 0.0}, 0, 0, 0};
  const double a_length = arc_to(a, c.tail);
  if (const auto x = window_crossing(a, tail, b, head)) {
    c.tail = x->first, c.head = x->second;
    c.trimmed = a_length - arc_to(a, c.tail) + arc_to(b, c.head);
    return c;
  }
  // An end beside the other's first overlap_px (nearest there, not farther along it): it ran on
  // past the start, or the next piece came down before the last one lifted.
  const Eigen::Vector2d e = position(a.back()), st = position(b.front());
  const auto [on_head, de] = nearest_in(b, end_window(b, true, 2 * o.overlap_px), e);
  const auto [on_tail, ds] = nearest_in(a, end_window(a, false, 2 * o.overlap_px), st);
  const double past_start = arc_to(b, on_head), before_end = a_length - arc_to(a, on_tail);
  const double beside = std::min(limit, o.beside_px);
  const bool e_beside = de <= beside && past_start > 0.5 && past_start <= o.overlap_px;
  const bool s_beside = ds <= beside && before_end > 0.5 && before_end <= o.overlap_px;
  if (e_beside && (!s_beside || de <= ds)) {
    c.head = on_head, c.cost = c.gap = de, c.trimmed = past_start;
    return c;
  }
  if (s_beside) {
    c.tail = on_tail, c.cost = c.gap = ds, c.trimmed = before_end;
    return c;
  }
  const double gap = (st - e).norm();
  if (gap > limit || (st - e).dot(te) < -2.0) return std::nullopt;
  c.cost = c.gap = gap;
  return c;
}

/// Carries out a join: the strokes cut, then joined (or closed).
StrokeJoin carry_out(std::vector<CleanStroke>& s, const Candidate& c) {
  const auto& a = s[c.a].points;
  const auto& b = s[c.b].points;
  std::vector<StrokePoint> joined;
  if (c.a == c.b) {
    joined.push_back(at(b, c.head));
    for (std::size_t k = c.head.i + 1; k <= c.tail.i; ++k) joined.push_back(a[k]);
  } else {
    joined.assign(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(c.tail.i + 1));
  }
  const StrokePoint end = at(a, c.tail);
  if ((position(end) - position(joined.back())).norm() > 1e-9) joined.push_back(end);
  StrokeJoin out{c.a == c.b, s[c.a].sources, s[c.b].sources, c.gap, c.trimmed};
  if (c.a == c.b) {
    if ((position(joined.back()) - position(joined.front())).norm() < 1e-9) joined.pop_back();
    s[c.a].points = std::move(joined);
    s[c.a].closed = true;
    return out;
  }
  const StrokePoint start = at(b, c.head);
  if ((position(start) - position(joined.back())).norm() > 1e-9) joined.push_back(start);
  joined.insert(joined.end(), b.begin() + static_cast<std::ptrdiff_t>(c.head.i + 1), b.end());
  s[c.a].points = std::move(joined);
  s[c.a].sources.insert(s[c.a].sources.end(), s[c.b].sources.begin(), s[c.b].sources.end());
  s.erase(s.begin() + static_cast<std::ptrdiff_t>(c.b));
  return out;
}

}  // namespace

// docs/contour_labels.md §3.1.
std::vector<StrokeJoin> join_strokes(std::vector<CleanStroke>& strokes, const StrokeJoinOptions& o) {
  std::vector<StrokeJoin> joins;
  while (true) {
    std::optional<Candidate> best;
    for (std::size_t a = 0; a < strokes.size(); ++a)
      for (std::size_t b = 0; b < strokes.size(); ++b) {
        if (strokes[a].closed || strokes[b].closed) continue;
        auto c = candidate(strokes, a, b, o);
        if (!c) continue;
        // Pieces join in the order they were drawn: a later stroke's end meeting an earlier one's
        // start (the last gap of a loop in pieces) waits unless it is much the closer.
        if (a != b && strokes[a].sources.front() > strokes[b].sources.front()) c->cost += o.piece_gap_px;
        if (!best || c->cost < best->cost) best = c;
      }
    if (!best) return joins;
    joins.push_back(carry_out(strokes, *best));
  }
}

}  // namespace inkshape::core
