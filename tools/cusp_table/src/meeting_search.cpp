#include "inkshape/cusp_table/meeting_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "inkshape/core/completion/hidden_contour.h"

namespace inkshape::cusp_table {

namespace {

struct Candidate {
  double x, y, theta, value;
};

}  // namespace

// seed §3.4.3, Figure 3.14 (right).
core::HiddenCuspEntry find_hidden_cusp(const WalkField& field, double alpha, double phi, double scale_steps,
                                       const MeetingSearchOptions& o) {
  const double cx = std::cos(alpha), cy = std::sin(alpha);
  const double cp = std::cos(phi), sp = std::sin(phi);
  // log P_tee(h, theta) + log P_cusp(h, theta) with h in normalized units; the cusp's field is the
  // walk field moved to the cusp and turned by phi, of the walks that leave it toward +y (its hidden
  // branch's side); the tee's walks may go either way.
  auto value = [&](double x, double y, double theta) {
    if (std::hypot(x, y) < o.min_distance || std::hypot(x - cx, y - cy) < o.min_distance)
      return -std::numeric_limits<double>::infinity();
    // The hidden piece the core will draw from the cusp to here must pass Rules 2 and 3 (by a margin,
    // so that interpolating between cells keeps it passing).
    const Eigen::Vector2d cusp(cx, cy), heading(cp, sp);
    const core::CubicBezier piece =
        core::completion_curve(cusp, heading, {x, y}, -Eigen::Vector2d(std::cos(theta), std::sin(theta)));
    if (core::cusp_branch_rule(cusp, heading, core::BranchSide::right, core::rule_probe(piece, true), cusp,
                               o.branch_margin) != core::PairRule::ok)
      return -std::numeric_limits<double>::infinity();
    const double hx = x * scale_steps, hy = y * scale_steps;
    const double a = field.log_density(hx, hy, theta);
    if (!std::isfinite(a)) return a;
    const double rx = hx - cx * scale_steps, ry = hy - cy * scale_steps;
    return a + field.log_density(cp * rx + sp * ry, -sp * rx + cp * ry, theta - phi, WalkSet::positive_side);
  };
  const double two_pi = 2.0 * std::numbers::pi;
  constexpr std::size_t kKeep = 4;
  std::array<Candidate, kKeep> best;
  best.fill({0, 0, 0, -std::numeric_limits<double>::infinity()});
  for (double x = o.x_min; x <= o.x_max + 1e-9; x += o.coarse_step)
    for (double y = -o.y_max; y <= o.y_max + 1e-9; y += o.coarse_step)
      for (int t = 0; t < o.coarse_theta; ++t) {
        const double theta = two_pi * t / o.coarse_theta;
        const double v = value(x, y, theta);
        if (v > best.back().value) {
          best.back() = {x, y, theta, v};
          std::sort(best.begin(), best.end(), [](const Candidate& l, const Candidate& r) { return l.value > r.value; });
        }
      }
  // Pattern search from each kept point: try +-step along x, y and theta, halve when nothing improves.
  Candidate top = best.front();
  for (Candidate c : best) {
    if (!std::isfinite(c.value)) continue;
    double step = o.coarse_step / 2, turn = two_pi / o.coarse_theta / 2;
    while (step >= o.finest_step) {
      bool moved = false;
      for (const auto& [dx, dy, dt] :
           {std::array<double, 3>{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}) {
        const Candidate n{c.x + dx * step, c.y + dy * step, c.theta + dt * turn, 0};
        const double v = value(n.x, n.y, n.theta);
        if (v > c.value) {
          c = {n.x, n.y, n.theta, v};
          moved = true;
        }
      }
      if (!moved) {
        step /= 2;
        turn /= 2;
      }
    }
    if (c.value > top.value) top = c;
  }
  const double theta = std::atan2(std::sin(top.theta), std::cos(top.theta));
  // Densities are per walk and per state: subtract log(walks) twice so values compare across runs.
  const double per_walk = 2.0 * std::log(static_cast<double>(std::max<std::uint64_t>(field.walks(), 1)));
  return {static_cast<float>(top.x), static_cast<float>(top.y), static_cast<float>(theta),
          static_cast<float>(top.value - per_walk)};
}

}  // namespace inkshape::cusp_table
