#include "inkshape/core/completion/stroke_smoothing.h"

#include <algorithm>
#include <cmath>

#include "inkshape/core/geometry/plane.h"

namespace inkshape::core {

// docs/contour_labels.md §3.2.
std::vector<StrokePoint> resample_evenly(const std::vector<StrokePoint>& p, bool closed, double spacing) {
  if (p.size() < 2) return p;
  std::vector<double> s{0};
  const std::size_t segments = closed ? p.size() : p.size() - 1;
  for (std::size_t i = 0; i < segments; ++i)
    s.push_back(s.back() + (position(p[(i + 1) % p.size()]) - position(p[i])).norm());
  const double length = s.back();
  if (length <= 0) return {p.front()};
  const std::size_t steps = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(length / spacing)));
  std::vector<StrokePoint> out;
  std::size_t i = 0;
  for (std::size_t k = 0; k <= steps; ++k) {
    if (closed && k == steps) break;  // the closing segment returns to the first point
    const double at = length * static_cast<double>(k) / static_cast<double>(steps);
    while (i + 1 < segments && s[i + 1] < at) ++i;
    const double seg = s[i + 1] - s[i];
    out.push_back(lerp(p[i], p[(i + 1) % p.size()], seg > 0 ? std::clamp((at - s[i]) / seg, 0.0, 1.0) : 0.0));
  }
  if (!closed) out.back() = p.back();
  return out;
}

namespace {

/// The turn at i between the chords k samples before and after it (0 where they leave the stroke).
double turn_at(const std::vector<StrokePoint>& p, bool closed, std::size_t i, std::size_t k) {
  const std::size_t n = p.size();
  if (!closed && (i < k || i + k >= n)) return 0;
  if (closed && 2 * k >= n) return 0;
  const Eigen::Vector2d here = position(p[i]);
  const Eigen::Vector2d before = here - position(p[(i + n - k) % n]), after = position(p[(i + k) % n]) - here;
  if (before.norm() == 0 || after.norm() == 0) return 0;
  return plane::angle_between(before, after);
}

}  // namespace

// docs/contour_labels.md §3.2.
std::vector<std::size_t> drawn_corners(const std::vector<StrokePoint>& p, bool closed, const StrokeSmoothingOptions& o) {
  const std::size_t n = p.size();
  const std::size_t k = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(o.corner_chord_px / o.spacing_px)));
  std::vector<double> turn(n);
  for (std::size_t i = 0; i < n; ++i) turn[i] = turn_at(p, closed, i, k);
  std::vector<std::size_t> corners;
  for (std::size_t i = 0; i < n; ++i) {
    if (turn[i] <= o.corner_angle || turn_at(p, closed, i, 2 * k) <= 0.7 * o.corner_angle) continue;
    bool sharpest = true;
    for (std::size_t d = 1; d <= k && sharpest; ++d) {
      const std::size_t a = closed ? (i + n - d) % n : (i >= d ? i - d : i), b = closed ? (i + d) % n : std::min(n - 1, i + d);
      sharpest = turn[a] < turn[i] && turn[b] <= turn[i];
    }
    if (sharpest) corners.push_back(i);
  }
  return corners;
}

namespace {

/// The Gaussian smoothing of the run of points from pin a to pin b (indices modulo n, b after a),
/// reflected through each pin: a point beyond it is the mirror image of the one as far inside.
void smooth_run(const std::vector<StrokePoint>& in, std::vector<StrokePoint>& out, std::size_t a, std::size_t len,
                const std::vector<double>& w) {
  const std::size_t n = in.size();
  const long r = static_cast<long>(w.size()) - 1, m = static_cast<long>(len);
  // j along the run, 0 at pin a and m at pin b; beyond them, reflected (and clamped for short runs).
  auto inside = [&](long j) { return position(in[(a + static_cast<std::size_t>(j)) % n]); };
  auto at = [&](long j) -> Eigen::Vector2d {
    if (j < 0) return 2 * inside(0) - inside(std::min(-j, m));
    if (j > m) return 2 * inside(m) - inside(std::max(2 * m - j, 0L));
    return inside(j);
  };
  for (long j = 1; j < m; ++j) {
    Eigen::Vector2d sum = w[0] * at(j);
    double total = w[0];
    for (long d = 1; d <= r; ++d) sum += w[static_cast<std::size_t>(d)] * (at(j - d) + at(j + d)), total += 2 * w[static_cast<std::size_t>(d)];
    StrokePoint& q = out[(a + static_cast<std::size_t>(j)) % n];
    q.x = sum.x() / total, q.y = sum.y() / total;
  }
}

}  // namespace

// docs/contour_labels.md §3.2.
std::vector<StrokePoint> smooth_stroke(const std::vector<StrokePoint>& points, bool closed, const StrokeSmoothingOptions& o) {
  const std::vector<StrokePoint> p = resample_evenly(points, closed, o.spacing_px);
  const std::size_t n = p.size();
  if (n < 3) return p;
  const double sigma = o.sigma_px / o.spacing_px;
  std::vector<double> w;
  for (int d = 0; d <= static_cast<int>(std::ceil(3 * sigma)); ++d) w.push_back(std::exp(-0.5 * d * d / (sigma * sigma)));
  std::vector<std::size_t> pins = drawn_corners(p, closed, o);
  if (!closed) {
    pins.insert(pins.begin(), 0);
    pins.push_back(n - 1);
  }
  std::vector<StrokePoint> out = p;
  if (pins.empty()) {
    // A closed stroke without corners: the Gaussian all the way round.
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Vector2d sum = w[0] * position(p[i]);
      double total = w[0];
      for (std::size_t d = 1; d < w.size(); ++d)
        sum += w[d] * (position(p[(i + n - (d % n)) % n]) + position(p[(i + d) % n])), total += 2 * w[d];
      out[i].x = sum.x() / total, out[i].y = sum.y() / total;
    }
    return out;
  }
  const std::size_t runs = closed ? pins.size() : pins.size() - 1;
  for (std::size_t r = 0; r < runs; ++r) {
    const std::size_t a = pins[r], b = pins[(r + 1) % pins.size()];
    smooth_run(p, out, a, closed && b <= a ? b + n - a : b - a, w);
  }
  return out;
}

}  // namespace inkshape::core
