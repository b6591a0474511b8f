#include "inkshape/core/curves/redraw.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

#include "inkshape/core/curves/redraw_alignment.h"
#include "inkshape/core/curves/sight_line_depths.h"

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

/// A point of the stroke where an epipolar line crosses it, at arc length s, and the stroke's
/// direction there.
struct Crossing {
  double s = 0;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  Eigen::Vector2d tangent = Eigen::Vector2d::UnitX();
};

std::vector<Eigen::Vector2d> resampled(const std::vector<Eigen::Vector2d>& stroke, double spacing) {
  std::vector<Eigen::Vector2d> out{stroke.front()};
  for (std::size_t i = 1; i < stroke.size(); ++i) {
    const Eigen::Vector2d a = stroke[i - 1], b = stroke[i];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int k = 1; k <= steps; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / steps));
  }
  return out;
}

/// The signed distance of x from the line (its left positive).
double side(const EpipolarLine& l, const Eigen::Vector2d& x) {
  const Eigen::Vector2d r = x - l.point;
  return l.direction.x() * r.y() - l.direction.y() * r.x();
}

/// Where a segment whose ends lie at signed distances sa and sb crosses the line (touching
/// counts), as the fraction along the segment.
std::optional<double> crossing_fraction(double sa, double sb) {
  if ((sa > 0 && sb > 0) || (sa < 0 && sb < 0) || sa == sb) return std::nullopt;
  return sa / (sa - sb);
}

std::optional<double> crossing(const EpipolarLine& l, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return crossing_fraction(side(l, a), side(l, b));
}

/// seed §5.1.2: segment i takes the first line from the one after the last match on.
std::vector<std::optional<Crossing>> seed_matches(const std::vector<EpipolarLine>& lines,
                                                  const std::vector<Eigen::Vector2d>& stroke) {
  std::vector<std::optional<Crossing>> match(lines.size());
  std::size_t next = 0;
  for (std::size_t i = 0; i + 1 < stroke.size() && next < lines.size(); ++i)
    for (std::size_t j = next; j < lines.size(); ++j)
      if (const auto f = crossing(lines[j], stroke[i], stroke[i + 1])) {
        match[j] = Crossing{0, stroke[i] + *f * (stroke[i + 1] - stroke[i]), (stroke[i + 1] - stroke[i]).normalized()};
        next = j + 1;
        break;
      }
  return match;
}

std::vector<std::vector<Crossing>> crossings(const std::vector<EpipolarLine>& lines,
                                             const std::vector<Eigen::Vector2d>& stroke) {
  std::vector<double> s{0};
  for (std::size_t i = 1; i < stroke.size(); ++i) s.push_back(s.back() + (stroke[i] - stroke[i - 1]).norm());
  std::vector<std::vector<Crossing>> out(lines.size());
  std::vector<double> sides(stroke.size());  // of the stroke's points, from one line at a time
  for (std::size_t j = 0; j < lines.size(); ++j) {
    for (std::size_t i = 0; i < stroke.size(); ++i) sides[i] = side(lines[j], stroke[i]);
    for (std::size_t i = 0; i + 1 < stroke.size(); ++i)
      if (const auto f = crossing_fraction(sides[i], sides[i + 1]))
        out[j].push_back({s[i] + *f * (s[i + 1] - s[i]), stroke[i] + *f * (stroke[i + 1] - stroke[i]),
                          (stroke[i + 1] - stroke[i]).normalized()});
  }
  return out;
}

/// A chain of matches ending at one candidate: how many points it matched, its unevenness, and
/// where it came from.
struct ChainEnd {
  int count = 0;
  double cost = 0;
  int from_point = -1, from_candidate = -1;
};

bool better(const ChainEnd& a, const ChainEnd& b) { return a.count != b.count ? a.count > b.count : a.cost < b.cost; }

/// The monotone matching (RedrawMatching::monotone) of the candidates, whose arc lengths along the
/// stroke the points must follow in order, and its score.
std::vector<std::optional<Crossing>> monotone_matches(const std::vector<std::vector<Crossing>>& cand, int window) {
  const std::size_t n = cand.size();
  std::vector<std::vector<ChainEnd>> best(n);
  ChainEnd top;
  int top_j = -1, top_c = -1;
  for (std::size_t j = 0; j < n; ++j) {
    best[j].resize(cand[j].size(), ChainEnd{1, 0, -1, -1});
    for (std::size_t c = 0; c < cand[j].size(); ++c) {
      ChainEnd& here = best[j][c];
      for (std::size_t k = j > static_cast<std::size_t>(window) ? j - window : 0; k < j; ++k)
        for (std::size_t d = 0; d < cand[k].size(); ++d) {
          const double ds = cand[j][c].s - cand[k][d].s;
          if (ds < 0) continue;
          const ChainEnd via{best[k][d].count + 1, best[k][d].cost + ds * ds / static_cast<double>(j - k),
                             static_cast<int>(k), static_cast<int>(d)};
          if (better(via, here)) here = via;
        }
      if (better(here, top)) std::tie(top, top_j, top_c) = std::tuple(here, static_cast<int>(j), static_cast<int>(c));
    }
  }
  std::vector<std::optional<Crossing>> match(n);
  for (int j = top_j, c = top_c; j >= 0;) {
    match[static_cast<std::size_t>(j)] = cand[static_cast<std::size_t>(j)][static_cast<std::size_t>(c)];
    const ChainEnd& e = best[static_cast<std::size_t>(j)][static_cast<std::size_t>(c)];
    std::tie(j, c) = std::pair(e.from_point, e.from_candidate);
  }
  return match;
}

/// Where each matched point goes along its sight line, and how much its match says: sin^2 of the
/// angle between its epipolar line and the stroke (a glancing crossing turns a pixel of the stroke
/// into much depth).
void measured_depths(const std::vector<Eigen::Vector3d>& curve, const Camera& previous, const Camera& current,
                     const std::vector<EpipolarLine>& lines, const std::vector<std::optional<Crossing>>& match,
                     std::vector<double>& t, std::vector<double>& w) {
  t.assign(curve.size(), 0.0);
  w.assign(curve.size(), 0.0);
  for (std::size_t j = 0; j < curve.size(); ++j)
    if (match[j]) {
      t[j] = sight_line_parameter(curve[j], previous, current, match[j]->at);
      const double sine = lines[j].direction.x() * match[j]->tangent.y() - lines[j].direction.y() * match[j]->tangent.x();
      w[j] = std::max(1e-6, sine * sine);
    }
}

/// The seed's step 4 with ours for the unmatched points: each matched point at its match, the
/// others as their matched neighbours (interpolated by index; the ends as the nearest match).
void interpolate_unmatched(const std::vector<std::optional<Crossing>>& match, std::vector<double>& t) {
  std::vector<std::size_t> known;
  for (std::size_t j = 0; j < match.size(); ++j)
    if (match[j]) known.push_back(j);
  for (std::size_t j = 0, k = 0; j < match.size(); ++j) {
    while (k + 1 < known.size() && known[k + 1] <= j) ++k;
    if (match[j]) continue;
    if (j < known.front() || k + 1 == known.size()) {
      t[j] = t[j < known.front() ? known.front() : known.back()];
    } else {
      const double u = static_cast<double>(j - known[k]) / static_cast<double>(known[k + 1] - known[k]);
      t[j] = (1 - u) * t[known[k]] + u * t[known[k + 1]];
    }
  }
}

/// The curve moved along its sight lines by `t`.
RedrawnCurve moved(const std::vector<Eigen::Vector3d>& curve, const Camera& previous,
                   const std::vector<std::optional<Crossing>>& match, const std::vector<double>& t) {
  RedrawnCurve out;
  for (std::size_t j = 0; j < curve.size(); ++j) {
    out.points.push_back(curve[j] + t[j] * previous.sight_line(curve[j]).direction);
    out.matched.push_back(match[j].has_value());
    out.matched_count += match[j].has_value();
  }
  return out;
}

}  // namespace

// seed §5.1.2 steps 3-4; docs/curves.md §3.
RedrawnCurve redraw_curve(const std::vector<Eigen::Vector3d>& curve, const Camera& previous, const Camera& current,
                          const std::vector<Eigen::Vector2d>& stroke, const RedrawOptions& o) {
  if (stroke.size() < 2) throw InvalidInput("a redraw stroke needs at least two points");
  if (curve.empty()) throw InvalidInput("there is no curve to redraw");
  const std::vector<EpipolarLine> lines = epipolar_lines(curve, previous, current);
  std::vector<double> t, w;
  if (o.matching == RedrawMatching::seed) {
    const auto match = seed_matches(lines, resampled(stroke, o.stroke_spacing_px));
    measured_depths(curve, previous, current, lines, match, t, w);
    if (std::none_of(w.begin(), w.end(), [](double x) { return x > 0; }))
      throw InvalidInput("the new stroke crosses none of the curve's epipolar lines");
    interpolate_unmatched(match, t);
    return moved(curve, previous, match, t);
  }
  // Ours: the stroke laid over the lines (its direction, size and place, §3b), matched in order (a
  // line crosses a straight segment where it crosses its pieces: no resampling), and the depths
  // fitted to the matches by how much each says (§3c).
  const RedrawAlignment aligned = align_redraw(lines, stroke, o.alignment);
  const auto match = monotone_matches(crossings(lines, aligned.stroke), o.window);
  measured_depths(curve, previous, current, lines, match, t, w);
  if (std::none_of(w.begin(), w.end(), [](double x) { return x > 0; }))
    throw InvalidInput("the new stroke crosses none of the curve's epipolar lines");
  interpolate_unmatched(match, t);
  // The smoothing's reach in points, from its reach along the curve as it was drawn.
  SightLineDepthOptions depths = o.depths;
  double drawn_px = 0;
  for (std::size_t j = 1; j < curve.size(); ++j)
    drawn_px += (previous.project(curve[j]) - previous.project(curve[j - 1])).head<2>().norm();
  depths.window = std::max(1.0, o.depths.window_px * static_cast<double>(curve.size() - 1) / std::max(drawn_px, 1e-9));
  RedrawnCurve out = moved(curve, previous, match, fit_sight_line_depths(t, w, depths));
  out.reversed = aligned.reversed;
  out.scale = aligned.scale;
  out.shift = aligned.shift;
  return out;
}

}  // namespace inkshape::core
