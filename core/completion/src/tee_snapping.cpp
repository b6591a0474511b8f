#include "inkshape/core/completion/tee_snapping.h"

#include <limits>
#include <optional>

#include "inkshape/core/geometry/plane.h"

namespace inkshape::core {

namespace {

/// A stroke's segments that an end of stroke `own` may meet: every segment of every other stroke
/// and those of its own stroke more than own_arc_px of arc away from that end.
struct Obstacles {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments;
};

Obstacles obstacles(const std::vector<CleanStroke>& s, std::size_t own, bool at_start, const TeeSnapOptions& o) {
  Obstacles out;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto& p = s[k].points;
    const std::size_t n = p.size(), segments = s[k].closed ? n : (n > 0 ? n - 1 : 0);
    std::vector<double> arc(n + 1, 0.0);
    for (std::size_t i = 1; i <= n && n > 1; ++i) arc[i] = arc[i - 1] + (position(p[i % n]) - position(p[i - 1])).norm();
    const double length = n > 1 ? arc[n - 1] : 0.0;
    for (std::size_t i = 0; i < segments; ++i) {
      if (k == own) {
        const double from_end = at_start ? arc[i] : length - arc[i + 1];
        if (from_end < o.own_arc_px) continue;
      }
      out.segments.emplace_back(position(p[i]), position(p[(i + 1) % n]));
    }
  }
  return out;
}

/// A cut back to a crossing: the point kept last, the crossing and the arc length cut away.
struct Overshoot {
  std::size_t kept = 0;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  double trimmed = 0;
};

/// The first crossing of the end's last overshoot_px with an obstacle, walking in from the end.
std::optional<Overshoot> overshoot(const std::vector<StrokePoint>& p, bool at_start, const Obstacles& obs,
                                   const TeeSnapOptions& o) {
  const std::vector<std::size_t> window = end_window(p, at_start, o.overshoot_px);
  double walked = 0;
  for (std::size_t k = 1; k < window.size(); ++k) {
    const Eigen::Vector2d outer = position(p[window[k - 1]]), inner = position(p[window[k]]);
    std::optional<Eigen::Vector2d> best;
    for (const auto& [a, b] : obs.segments)
      if (const auto x = plane::segment_crossing(inner, outer, a, b);
          x && (!best || (*x - outer).norm() < (*best - outer).norm()))
        best = x;
    if (best) return Overshoot{window[k], *best, walked + (*best - outer).norm()};
    walked += (outer - inner).norm();
  }
  return std::nullopt;
}

/// Where the end's straight continuation first meets an obstacle, within undershoot_px.
std::optional<Eigen::Vector2d> undershoot(const std::vector<StrokePoint>& p, bool at_start, const Obstacles& obs,
                                          const TeeSnapOptions& o) {
  const Eigen::Vector2d end = position(at_start ? p.front() : p.back());
  const Eigen::Vector2d out = at_start ? Eigen::Vector2d(-travel_direction(p, true, o.chord_px))
                                       : travel_direction(p, false, o.chord_px);
  const Eigen::Vector2d reach = end + o.undershoot_px * out;
  std::optional<Eigen::Vector2d> best;
  for (const auto& [a, b] : obs.segments)
    if (const auto x = plane::segment_crossing(end, reach, a, b); x && (!best || (*x - end).norm() < (*best - end).norm()))
      best = x;
  return best;
}

/// Snaps one end, if it needs it.
std::optional<TeeSnap> snap_end(std::vector<CleanStroke>& s, std::size_t k, bool at_start, const TeeSnapOptions& o) {
  auto& p = s[k].points;
  if (p.size() < 2) return std::nullopt;
  const Obstacles obs = obstacles(s, k, at_start, o);
  TeeSnap snap{s[k].sources, at_start, 0, 0, Eigen::Vector2d::Zero()};
  if (const auto cut = overshoot(p, at_start, obs, o)) {
    if (cut->trimmed < 1e-6) return std::nullopt;  // it ends on the contour already
    StrokePoint end = p[cut->kept];
    end.x = cut->at.x(), end.y = cut->at.y();
    if (at_start) {
      p.erase(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(cut->kept));
      p.insert(p.begin(), end);
    } else {
      p.resize(cut->kept + 1);
      p.push_back(end);
    }
    snap.trimmed_px = cut->trimmed;
    snap.at = cut->at;
    return snap;
  }
  if (const auto x = undershoot(p, at_start, obs, o)) {
    StrokePoint end = at_start ? p.front() : p.back();
    snap.extended_px = (position(end) - *x).norm();
    if (snap.extended_px < 1e-9) return std::nullopt;
    end.x = x->x(), end.y = x->y();
    if (at_start)
      p.insert(p.begin(), end);
    else
      p.push_back(end);
    snap.at = *x;
    return snap;
  }
  return std::nullopt;
}

}  // namespace

// docs/contour_labels.md §3.3.
std::vector<TeeSnap> snap_tee_ends(std::vector<CleanStroke>& strokes, const TeeSnapOptions& o) {
  std::vector<TeeSnap> snaps;
  for (std::size_t k = 0; k < strokes.size(); ++k) {
    if (strokes[k].closed) continue;
    for (const bool at_start : {true, false})
      if (auto snap = snap_end(strokes, k, at_start, o)) snaps.push_back(std::move(*snap));
  }
  return snaps;
}

}  // namespace inkshape::core
