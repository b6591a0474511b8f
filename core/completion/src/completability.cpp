#include "inkshape/core/completion/completability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "inkshape/core/geometry/plane.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

// Stems that meet the occluding contour closer than this to tangent (radians) arrive from neither
// side as far as the drawing can tell.
constexpr double kTangentTeeRadians = 10.0 * std::numbers::pi / 180.0;

using Reason = UncompletableDrawing::Reason;

std::string strokes_of(const ContourChain& c) {
  std::string s = c.strokes.size() == 1 ? "stroke " : "strokes ";
  for (std::size_t i = 0; i < c.strokes.size(); ++i) s += (i ? "+" : "") + std::to_string(c.strokes[i]);
  return s;
}

// The visible contours on a pixel grid and the region reachable from its border without crossing
// them (4-connected fill; the contours are drawn 8-connected, which a 4-connected fill cannot cross).
class OuterRegion {
 public:
  explicit OuterRegion(const ContourJunctions& j) {
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const auto& c : j.chains)
      for (const auto& p : c.points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    const double margin = 16;
    origin_ = lo.array() - margin;
    const Eigen::Vector2d size = (hi - lo).array() + 2 * margin;
    cell_ = std::max({1.0, size.x() / 4096, size.y() / 4096});
    w_ = static_cast<int>(std::ceil(size.x() / cell_)) + 1;
    h_ = static_cast<int>(std::ceil(size.y() / cell_)) + 1;
    state_.assign(static_cast<std::size_t>(w_) * h_, 0);
    for (const auto& c : j.chains) {
      const auto& q = c.points;
      const std::size_t segs = c.closed ? q.size() : q.size() - 1;
      for (std::size_t i = 0; i < segs; ++i) draw(q[i], q[(i + 1) % q.size()]);
    }
    for (const auto& e : j.endpoints)  // a tee's stroke reaches the contour it ends on
      if (e.kind == EndpointKind::tee) {
        const auto& q = j.chains[static_cast<std::size_t>(e.chain)].points;
        draw(e.at_start ? q.front() : q.back(), e.position);
      }
    fill();
  }

  /// 1: outer, 0: enclosed, -1: on a contour (unknown).
  int classify(const Eigen::Vector2d& p) const {
    const int x = static_cast<int>(std::floor((p.x() - origin_.x()) / cell_)),
              y = static_cast<int>(std::floor((p.y() - origin_.y()) / cell_));
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return 1;
    const char s = state_[static_cast<std::size_t>(y) * w_ + x];
    return s == kWall ? -1 : s == kOuter ? 1 : 0;
  }
  /// Classifies the first of several points along a ray that is not on a contour.
  int classify_along(const Eigen::Vector2d& p, const Eigen::Vector2d& dir, double from) const {
    for (double d = from; d <= from + 8; d += 1.0) {
      const int c = classify(p + d * dir);
      if (c >= 0) return c;
    }
    return -1;
  }

 private:
  static constexpr char kWall = 1, kOuter = 2;
  void draw(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const int n = static_cast<int>(std::ceil((b - a).norm() / (0.5 * cell_))) + 1;
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
      const int x = static_cast<int>(std::floor((p.x() - origin_.x()) / cell_)),
                y = static_cast<int>(std::floor((p.y() - origin_.y()) / cell_));
      if (x >= 0 && y >= 0 && x < w_ && y < h_) state_[static_cast<std::size_t>(y) * w_ + x] = kWall;
    }
  }
  void fill() {
    std::vector<std::size_t> stack;
    auto push = [&](int x, int y) {
      if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
      char& s = state_[static_cast<std::size_t>(y) * w_ + x];
      if (s != 0) return;
      s = kOuter;
      stack.push_back(static_cast<std::size_t>(y) * w_ + x);
    };
    for (int x = 0; x < w_; ++x) {
      push(x, 0);
      push(x, h_ - 1);
    }
    for (int y = 0; y < h_; ++y) {
      push(0, y);
      push(w_ - 1, y);
    }
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      const int x = static_cast<int>(i % w_), y = static_cast<int>(i / w_);
      push(x + 1, y);
      push(x - 1, y);
      push(x, y + 1);
      push(x, y - 1);
    }
  }
  Eigen::Vector2d origin_;
  double cell_ = 1;
  int w_ = 0, h_ = 0;
  std::vector<char> state_;
};

}  // namespace

// seed §3.4.6, Figure 3.2.
void check_completable(const ContourJunctions& j, const CompletabilityOptions& o) {
  const OuterRegion outer(j);
  for (const auto& e : j.endpoints) {
    const ContourChain& ch = j.chains[static_cast<std::size_t>(e.chain)];
    if (e.kind == EndpointKind::cusp) {
      if (outer.classify_along(e.position, -e.direction, o.probe_px) != 1) continue;
      bool meets = false;
      for (const auto& f : j.endpoints)
        if ((f.chain == e.chain && f.kind == EndpointKind::tee) || f.touched_chain == e.chain) meets = true;
      if (!meets)
        throw UncompletableDrawing(
            Reason::open_segment,
            "open segment: " + strokes_of(ch) + " from " + plane::describe(ch.points.front()) + " to " +
                plane::describe(ch.points.back()) +
                " lies outside every outline and meets no other contour, so no surface can have it as its outline");
      throw UncompletableDrawing(Reason::cusp_in_outer_region,
                                 "cusp in the outer region: " + strokes_of(ch) + " ends at " +
                                     plane::describe(e.position) +
                                     " outside every outline (a cusp needs surface around it)");
    } else if (outer.classify_along(e.position, e.direction, o.probe_px) == 1) {
      throw UncompletableDrawing(
          Reason::tee_in_outer_region,
          "T-junction in the outer region: " + strokes_of(ch) + " ends at " + plane::describe(e.position) +
              " on a contour with nothing behind it (its hidden continuation would lie outside every outline)");
    }
  }
  for (const auto& ch : j.chains) {
    const auto& q = ch.points;
    const std::size_t segs = ch.closed ? q.size() : q.size() - 1;
    for (std::size_t i = 0; i < segs; ++i) {
      const Eigen::Vector2d a = q[i], b = q[(i + 1) % q.size()];
      if ((b - a).norm() == 0) continue;
      if (outer.classify_along(0.5 * (a + b), plane::user_left(b - a), o.probe_px) == 1)
        throw UncompletableDrawing(Reason::clockwise_outline,
                                   ch.closed ? "clockwise outermost contour: " + strokes_of(ch) +
                                                   " runs clockwise (the surface lies to the left of a stroke, so an "
                                                   "outline is drawn counter-clockwise)"
                                             : "the outer region lies on the surface side of " + strokes_of(ch) +
                                                   " near " + plane::describe(a) +
                                                   " (the surface lies to the left of a stroke: reverse it)");
    }
  }
  for (const auto& e : j.endpoints) {
    if (e.kind != EndpointKind::tee) continue;
    const auto& q = j.chains[static_cast<std::size_t>(e.touched_chain)].points;
    const Eigen::Vector2d along = q[(e.touched_segment + 1) % q.size()] - q[e.touched_segment];
    // The stem arrives at the occluding contour from its right (Rule 1's other half), along its
    // tangent at the end (a chord, not its last segment, which a snapped end may have made tiny).
    // A stem within a few degrees of tangent is not decided by it: drawing noise turns either way.
    const Eigen::Vector2d arriving = e.direction;
    if (plane::user_left(along).dot(arriving) < -std::sin(kTangentTeeRadians))
      throw UncompletableDrawing(
          Reason::tee_from_surface_side,
          "T-junction at " + plane::describe(e.position) + ": " +
              strokes_of(j.chains[static_cast<std::size_t>(e.chain)]) +
              " arrives from the surface side of the contour it ends on, where it would be hidden");
  }
}

}  // namespace inkshape::core
