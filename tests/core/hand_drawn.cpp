#include "hand_drawn.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace inkshape::core::test_hand {

namespace {

/// A polyline by arc length: position and unit tangent at any s (clamped, or wrapped when closed).
class ArcPath {
 public:
  ArcPath(std::vector<Eigen::Vector2d> p, bool closed) : p_(std::move(p)), closed_(closed) {
    if (closed_) p_.push_back(p_.front());
    s_.push_back(0);
    for (std::size_t i = 1; i < p_.size(); ++i) s_.push_back(s_.back() + (p_[i] - p_[i - 1]).norm());
  }
  double length() const { return s_.back(); }
  bool closed() const { return closed_; }
  Eigen::Vector2d at(double s) const {
    const std::size_t i = segment(s);
    const double u = s_[i + 1] > s_[i] ? (wrap(s) - s_[i]) / (s_[i + 1] - s_[i]) : 0.0;
    return p_[i] + std::clamp(u, 0.0, 1.0) * (p_[i + 1] - p_[i]);
  }
  /// The tangent as the chord over +-3 px (an exact stroke is smooth at that scale).
  Eigen::Vector2d tangent(double s) const {
    const double a = closed_ ? s - 3 : std::max(0.0, s - 3), b = closed_ ? s + 3 : std::min(length(), s + 3);
    const Eigen::Vector2d d = at(b) - at(a);
    return d.norm() > 0 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::UnitX();
  }

 private:
  double wrap(double s) const {
    if (!closed_) return std::clamp(s, 0.0, length());
    const double l = length();
    return s - std::floor(s / l) * l;
  }
  std::size_t segment(double s) const {
    const double w = wrap(s);
    const auto it = std::upper_bound(s_.begin(), s_.end(), w);
    const std::size_t i = it == s_.begin() ? 0 : static_cast<std::size_t>(it - s_.begin()) - 1;
    return std::min(i, s_.size() - 2);
  }
  std::vector<Eigen::Vector2d> p_;
  bool closed_;
  std::vector<double> s_;
};

/// Whether an end of exact stroke k lies on another contour (or on its own, far along it).
bool ends_on_contour(const std::vector<std::vector<Eigen::Vector2d>>& strokes, std::size_t k, bool at_start,
                     double tee_px) {
  const auto& own = strokes[k];
  const Eigen::Vector2d end = at_start ? own.front() : own.back();
  for (std::size_t j = 0; j < strokes.size(); ++j) {
    if (j != k) {
      if (distance_to_polyline(end, strokes[j], 0, 0) <= tee_px) return true;
      continue;
    }
    // Its own stroke counts 40 px of arc away from the end.
    double s = 0;
    std::size_t near = 0;
    for (std::size_t i = 1; i < own.size() && s < 40; ++i)
      s += (own[at_start ? i : own.size() - 1 - i] - own[at_start ? i - 1 : own.size() - i]).norm(), near = i;
    const std::size_t lo = at_start ? 0 : own.size() - 1 - near, hi = at_start ? near : own.size();
    if (distance_to_polyline(end, own, lo, hi) <= tee_px) return true;
  }
  return false;
}

/// The hand's displacement across a stroke: three sines of long wavelength, at most `amplitude`.
class Wobble {
 public:
  Wobble(std::mt19937& rng, const HandOptions& o) : amplitude_(o.wobble_px) {
    std::uniform_real_distribution<double> wl(o.wobble_wavelength_min_px, o.wobble_wavelength_max_px), ph(0, 2 * M_PI),
        w(0.3, 1.0);
    double sum = 0;
    for (auto& t : terms_) t = {wl(rng), ph(rng), w(rng)}, sum += t[2];
    for (auto& t : terms_) t[2] /= sum;
  }
  double operator()(double s) const {
    double v = 0;
    for (const auto& t : terms_) v += t[2] * std::sin(2 * M_PI * s / t[0] + t[1]);
    return amplitude_ * v;
  }

 private:
  double amplitude_;
  std::array<std::array<double, 3>, 3> terms_{};
};

/// One piece of a stroke: the arc-length range it covers (beyond [0, L] an open path continues
/// straight along its end tangent) and a sideways offset at its start that fades over 15 px.
struct Piece {
  double from = 0, to = 0, start_offset = 0;
};

/// Samples a piece as the hand draws it.
Stroke draw_piece(const ArcPath& path, const Piece& piece, const Wobble& wobble, std::mt19937& rng,
                  const HandOptions& o) {
  std::normal_distribution<double> jitter(0.0, o.jitter_px);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double speed_wavelength = 40 + 80 * unit(rng), speed_phase = 2 * M_PI * unit(rng);
  auto point = [&](double s) {
    Eigen::Vector2d base, t;
    if (!path.closed() && s < 0) {
      t = path.tangent(0), base = path.at(0) + s * t;
    } else if (!path.closed() && s > path.length()) {
      t = path.tangent(path.length()), base = path.at(path.length()) + (s - path.length()) * t;
    } else {
      t = path.tangent(s), base = path.at(s);
    }
    const Eigen::Vector2d n(-t.y(), t.x());
    const double fade = std::max(0.0, 1.0 - (s - piece.from) / 15.0);
    const Eigen::Vector2d p = base + (wobble(s) + piece.start_offset * fade) * n;
    return Eigen::Vector2d(p.x() + jitter(rng), p.y() + jitter(rng));
  };
  Stroke out;
  out.has_pressure = true;
  for (double s = piece.from;;) {
    const Eigen::Vector2d p = point(s);
    out.points.push_back({p.x(), p.y(), 0.6, 0});
    if (s >= piece.to) break;
    const double speed = 0.5 + 0.5 * std::sin(2 * M_PI * (s - piece.from) / speed_wavelength + speed_phase);
    const double step = o.spacing_min_px +
                        (o.spacing_max_px - o.spacing_min_px) * std::clamp(speed + 0.2 * (unit(rng) - 0.5), 0.0, 1.0);
    s = std::min(piece.to, s + step);
  }
  return out;
}

/// Where a stroke's pieces begin and end: the whole stroke, its ends moved as a hand moves them,
/// cut at up to two places where the pen lifted and came down again.
std::vector<Piece> pieces_of(const ArcPath& path, bool tee_at_start, bool tee_at_end, const Wobble& wobble,
                             const std::vector<Eigen::Vector2d>& ends, std::mt19937& rng, const HandOptions& o) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double l = path.length();
  double from = 0, to = l;
  if (path.closed()) {
    // The loop's end: short of its start (the ends at most loop_gap_px apart, the wobble's sideways
    // difference included), or on past it.
    if (unit(rng) < 0.5) {
      const double miss = 1.0 + (o.loop_gap_px - 1.0) * unit(rng);
      double gap = miss;
      for (int k = 0; k < 3; ++k) {
        const double side = wobble(l - gap) - wobble(0);
        gap = std::sqrt(std::max(0.25, miss * miss - side * side));
      }
      to = l - gap;
    } else {
      to = l + 0.5 + (o.loop_overlap_px - 0.5) * unit(rng);
    }
  } else {
    // Short of the contour (inside [0, l]) or past it (beyond, straight on along the end tangent).
    if (tee_at_start) from = -o.end_miss_px + 2 * o.end_miss_px * unit(rng);
    if (tee_at_end) to = l - o.end_miss_px + 2 * o.end_miss_px * unit(rng);
  }
  // A person lifts the pen along a contour, not where it meets another (`ends`: every stroke's ends).
  std::vector<double> cuts;
  if (unit(rng) < o.piece_probability && l > 120) {
    const int n = 1 + static_cast<int>(unit(rng) * (o.max_pieces - 1));  // 2 to max_pieces pieces
    for (int k = 0; k < n; ++k)
      for (int attempt = 0; attempt < 20; ++attempt) {
        const double c = from + (to - from) * (k + 0.6 * unit(rng) + 0.2) / n;
        bool clear = true;
        for (const Eigen::Vector2d& e : ends) clear = clear && (path.at(c) - e).norm() > 30;
        if (!clear) continue;
        cuts.push_back(c);
        break;
      }
  }
  std::vector<Piece> out;
  double start = from, offset = 0;
  for (double c : cuts) {
    // The next piece comes down before, after or beside the lift, within piece_gap_px.
    const double along = -0.6 * o.piece_gap_px + 1.2 * o.piece_gap_px * unit(rng);
    const double side = std::copysign(
        std::sqrt(std::max(0.0, o.piece_gap_px * o.piece_gap_px * 0.8 - along * along)) * unit(rng), unit(rng) - 0.5);
    out.push_back({start, c, offset});
    start = c + along, offset = side;
  }
  out.push_back({start, to, offset});
  return out;
}
}  // namespace

std::vector<Eigen::Vector2d> positions(const Stroke& s) {
  std::vector<Eigen::Vector2d> p;
  for (const StrokePoint& q : s.points) p.emplace_back(q.x, q.y);
  return p;
}

double distance_to_polyline(const Eigen::Vector2d& x, const std::vector<Eigen::Vector2d>& p, std::size_t skip_lo,
                            std::size_t skip_hi) {
  double best = 1e300;
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (i > skip_lo && i <= skip_hi) continue;
    const Eigen::Vector2d ab = p[i] - p[i - 1];
    const double t = ab.squaredNorm() > 0 ? std::clamp((x - p[i - 1]).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p[i - 1] + t * ab - x).norm());
  }
  return best;
}

Sketch hand_drawn(const Sketch& exact, std::uint32_t seed, const HandOptions& o) {
  std::mt19937 rng(seed);
  std::vector<std::vector<Eigen::Vector2d>> strokes;
  for (const Stroke& s : exact.strokes) strokes.push_back(positions(s));
  Sketch out = exact;
  out.strokes.clear();
  std::vector<Eigen::Vector2d> ends;
  for (const auto& p : strokes)
    if (!p.empty() && (p.front() - p.back()).norm() >= 1.0) ends.insert(ends.end(), {p.front(), p.back()});
  for (std::size_t k = 0; k < strokes.size(); ++k) {
    std::vector<Eigen::Vector2d> p = strokes[k];
    const bool closed = p.size() > 3 && (p.front() - p.back()).norm() < 1.0;
    if (closed) p.pop_back();
    const ArcPath path(p, closed);
    const bool tee_start = !closed && ends_on_contour(strokes, k, true, o.tee_px);
    const bool tee_end = !closed && ends_on_contour(strokes, k, false, o.tee_px);
    const Wobble wobble(rng, o);
    for (const Piece& piece : pieces_of(path, tee_start, tee_end, wobble, ends, rng, o))
      out.strokes.push_back(draw_piece(path, piece, wobble, rng, o));
  }
  return out;
}

std::vector<Eigen::Vector2d> hand_drawn_line(const std::vector<Eigen::Vector2d>& exact, std::uint32_t seed,
                                             const HandOptions& o) {
  std::mt19937 rng(seed);
  const ArcPath path(exact, false);
  const Wobble wobble(rng, o);
  const Stroke s = draw_piece(path, Piece{0, path.length(), 0}, wobble, rng, o);
  std::vector<Eigen::Vector2d> out;
  for (const StrokePoint& p : s.points) out.emplace_back(p.x, p.y);
  return out;
}

std::vector<Eigen::Vector2d> hand_redrawn(const std::vector<Eigen::Vector2d>& exact, std::uint32_t seed,
                                          const RedrawHand& o) {
  std::mt19937 rng(seed * 7919u + 13u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double scale = 1 + (unit(rng) < 0.5 ? -1 : 1) * (o.scale_min + (o.scale_max - o.scale_min) * unit(rng));
  const double angle = 2 * M_PI * unit(rng), shift = o.shift_px * unit(rng);
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : exact) centre += p / static_cast<double>(exact.size());
  centre += 20 * Eigen::Vector2d(unit(rng) - 0.5, unit(rng) - 0.5);
  std::vector<Eigen::Vector2d> moved;
  for (const auto& p : exact)
    moved.push_back(centre + scale * (p - centre) + shift * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  return hand_drawn_line(moved, seed, o.hand);
}

}  // namespace inkshape::core::test_hand
