#include "inkshape/core/curves/redraw_alignment.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace inkshape::core {

namespace {

Eigen::Vector2d normal(const EpipolarLine& l) { return {-l.direction.y(), l.direction.x()}; }

/// How far the stroke's ends lie from the curve's ends: across their lines, and along them.
struct EndFit {
  double across = 0, along = 0;
};
EndFit end_fit(const std::vector<EpipolarLine>& lines, const std::vector<Eigen::Vector2d>& stroke, bool reversed) {
  const EpipolarLine &first = lines.front(), &last = lines.back();
  const Eigen::Vector2d& a = reversed ? stroke.back() : stroke.front();
  const Eigen::Vector2d& b = reversed ? stroke.front() : stroke.back();
  return {std::abs(normal(first).dot(a - first.point)) + std::abs(normal(last).dot(b - last.point)),
          std::abs(first.direction.dot(a - first.point)) + std::abs(last.direction.dot(b - last.point))};
}

bool runs_backwards(const std::vector<EpipolarLine>& lines, const std::vector<Eigen::Vector2d>& stroke,
                    const RedrawAlignmentOptions& o) {
  const EndFit f = end_fit(lines, stroke, false), b = end_fit(lines, stroke, true);
  auto decides = [&](double x, double y) { return std::abs(x - y) > std::max(o.decisive_px, 0.25 * std::max(x, y)); };
  if (decides(f.across, b.across)) return b.across < f.across;
  if (decides(f.across + f.along, b.across + b.along)) return b.across + b.along < f.across + f.along;
  // Both ends where the curve's both are (a wave seen end-on): the two readings are the same two
  // drawings; the stroke is taken as drawn the way the curve was.
  return false;
}

/// The coordinate across the lines that no depth changes: the offset along `across` when the lines
/// are parallel (an orthographic previous view), else the angle about their common point, the
/// epipole (a perspective one: every sight line passes through its eye). Every point of a line has
/// the line's coordinate, so a curve's extreme lines and a stroke's extreme points compare.
class AcrossLines {
 public:
  AcrossLines(const std::vector<EpipolarLine>& lines, const Eigen::Vector2d& across, const Eigen::Vector2d& middle)
      : across_(across) {
    Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
    Eigen::Vector2d r = Eigen::Vector2d::Zero();
    for (const EpipolarLine& l : lines) {
      const Eigen::Vector2d n = normal(l);
      a += n * n.transpose(), r += n * n.dot(l.point);
    }
    // Lines within a degree of parallel have no epipole worth the name.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(a);
    if (eig.eigenvalues()[0] <= 3e-4 * eig.eigenvalues()[1]) return;
    epipole_ = a.ldlt().solve(r);
    reference_ = middle - epipole_;
    converging_ = reference_.norm() > 0;
  }
  double operator()(const Eigen::Vector2d& x) const {
    if (!converging_) return across_.dot(x);
    const Eigen::Vector2d d = x - epipole_;
    return std::atan2(reference_.x() * d.y() - reference_.y() * d.x(), reference_.dot(d));
  }

 private:
  Eigen::Vector2d across_, epipole_ = Eigen::Vector2d::Zero(), reference_ = Eigen::Vector2d::UnitX();
  bool converging_ = false;
};

/// One row of the fit: n . T(x) = n . p, with T(x) = m + s (x - m) + tau u, u across the lines;
/// unknowns (s, tau). A shift along the lines is a change of depth, which is the redraw's to say.
void add_row(Eigen::Matrix2d& a, Eigen::Vector2d& r, const Eigen::Vector2d& n, const Eigen::Vector2d& u,
             const Eigen::Vector2d& x, const Eigen::Vector2d& m, const Eigen::Vector2d& p) {
  const Eigen::Vector2d row(n.dot(x - m), n.dot(u));
  a += row * row.transpose();
  r += row * n.dot(p - m);
}

}  // namespace

// docs/curves.md §3b.
RedrawAlignment align_redraw(const std::vector<EpipolarLine>& lines, const std::vector<Eigen::Vector2d>& drawn,
                             const RedrawAlignmentOptions& o) {
  RedrawAlignment out;
  out.reversed = runs_backwards(lines, drawn, o);
  out.stroke = drawn;
  if (out.reversed) std::reverse(out.stroke.begin(), out.stroke.end());
  const std::vector<Eigen::Vector2d>& s = out.stroke;
  Eigen::Vector2d m = Eigen::Vector2d::Zero(), across = Eigen::Vector2d::Zero();
  for (const auto& q : s) m += q / static_cast<double>(s.size());
  for (const auto& l : lines) across += normal(l) * (normal(l).dot(normal(lines.front())) < 0 ? -1.0 : 1.0);
  across.normalize();
  double radius = 0;
  for (const auto& q : s) radius = std::max(radius, (q - m).norm());
  // The ends on their lines; the extremes across the lines on the curve's extremes.
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  add_row(a, r, normal(lines.front()), across, s.front(), m, lines.front().point);
  add_row(a, r, normal(lines.back()), across, s.back(), m, lines.back().point);
  const AcrossLines coordinate(lines, across, m);
  auto by_coordinate = [&](const auto& x, const auto& y) { return coordinate(x) < coordinate(y); };
  const auto [stroke_lo, stroke_hi] = std::minmax_element(s.begin(), s.end(), by_coordinate);
  const auto [curve_lo, curve_hi] = std::minmax_element(
      lines.begin(), lines.end(), [&](const auto& x, const auto& y) { return coordinate(x.point) < coordinate(y.point); });
  // Each extreme of the stroke on the line of the curve's extreme.
  add_row(a, r, normal(*curve_lo), across, *stroke_lo, m, curve_lo->point);
  add_row(a, r, normal(*curve_hi), across, *stroke_hi, m, curve_hi->point);
  // Nothing changes where the lines cannot tell: a pull to s = 1, tau = 0.
  const double mu = o.regularization;
  a += Eigen::Vector2d(mu * radius * radius, mu).asDiagonal();
  r += Eigen::Vector2d(mu * radius * radius, 0);
  const Eigen::Vector2d x = a.ldlt().solve(r);
  out.scale = std::clamp(x[0], 1 - o.max_scale_error, 1 + o.max_scale_error);
  out.shift = std::clamp(x[1], -o.max_shift_px, o.max_shift_px) * across;
  for (auto& q : out.stroke) q = m + out.scale * (q - m) + out.shift;
  return out;
}

}  // namespace inkshape::core
