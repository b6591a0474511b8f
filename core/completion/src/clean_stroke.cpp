#include "inkshape/core/completion/clean_stroke.h"

namespace inkshape::core {

StrokePoint lerp(const StrokePoint& a, const StrokePoint& b, double u) {
  return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.pressure + u * (b.pressure - a.pressure),
          a.t + u * (b.t - a.t)};
}

double stroke_length(const CleanStroke& s) {
  double l = 0;
  const std::size_t n = s.points.size();
  for (std::size_t i = 1; i < n; ++i) l += (position(s.points[i]) - position(s.points[i - 1])).norm();
  if (s.closed && n > 1) l += (position(s.points.front()) - position(s.points.back())).norm();
  return l;
}

Eigen::Vector2d travel_direction(const std::vector<StrokePoint>& p, bool at_start, double chord) {
  const std::size_t n = p.size();
  if (n < 2) return Eigen::Vector2d::UnitX();
  const Eigen::Vector2d end = position(at_start ? p.front() : p.back());
  Eigen::Vector2d other = position(at_start ? p[1] : p[n - 2]);
  for (std::size_t k = 1; k < n && (other - end).norm() < chord; ++k) other = position(at_start ? p[k] : p[n - 1 - k]);
  const Eigen::Vector2d d = at_start ? Eigen::Vector2d(other - end) : Eigen::Vector2d(end - other);
  return d.norm() > 0 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::UnitX();
}

std::vector<std::size_t> end_window(const std::vector<StrokePoint>& p, bool at_start, double arc) {
  std::vector<std::size_t> out;
  const std::size_t n = p.size();
  double s = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = at_start ? k : n - 1 - k;
    if (k > 0) s += (position(p[i]) - position(p[at_start ? i - 1 : i + 1])).norm();
    out.push_back(i);
    if (s > arc) break;
  }
  return out;
}

}  // namespace inkshape::core
