#include "inkshape/core/contour/component_tilt.h"

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "inkshape/core/geometry/polyline.h"

#include "surface_operators.h"

namespace inkshape::core {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

/// Sum over loops of the lifted area / perimeter^2 (Brady and Yuille's compactness) in the plane
/// with depth gradient g: a drawn area A lifts to A sqrt(1 + |g|^2). `areas`: each loop's drawn
/// area, which no plane changes.
double compactness(const std::vector<std::vector<Eigen::Vector2d>>& loops, const std::vector<double>& areas,
                   const Eigen::Vector2d& g) {
  double sum = 0;
  for (std::size_t k = 0; k < loops.size(); ++k) {
    const auto& loop = loops[k];
    double perimeter = 0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Eigen::Vector2d d = loop[(i + 1) % loop.size()] - loop[i];
      const double dz = g.dot(d);
      perimeter += std::sqrt(d.squaredNorm() + dz * dz);
    }
    if (perimeter > 0) sum += areas[k] * std::sqrt(1 + g.squaredNorm()) / (perimeter * perimeter);
  }
  return sum;
}

Eigen::Vector2d gradient_of(double tilt, double direction) {
  return std::tan(tilt * kDegree) * Eigen::Vector2d(std::cos(direction * kDegree), std::sin(direction * kDegree));
}

/// The fold loops of every component (indexed by its representative vertex), walked edge by edge
/// (every fold vertex has two fold edges: the contour generator is a set of closed curves, hidden
/// parts included).
std::map<int, std::vector<std::vector<Eigen::Vector2d>>> fold_loops(const PlanarTriangulation& t, const Paneling& p,
                                                                    const std::vector<int>& comp) {
  std::vector<std::vector<std::size_t>> at(p.vertex_count());
  for (std::size_t e = 0; e < p.folds.size(); ++e)
    at[static_cast<std::size_t>(p.folds[e].first)].push_back(e), at[static_cast<std::size_t>(p.folds[e].second)].push_back(e);
  std::vector<char> used(p.folds.size(), 0);
  std::map<int, std::vector<std::vector<Eigen::Vector2d>>> loops;
  for (std::size_t e0 = 0; e0 < p.folds.size(); ++e0) {
    if (used[e0]) continue;
    std::vector<Eigen::Vector2d> loop;
    int v = p.folds[e0].first;
    for (std::size_t e = e0; e != p.folds.size();) {
      used[e] = 1;
      loop.push_back(surface_operators::position(t, p, v));
      v = p.folds[e].first == v ? p.folds[e].second : p.folds[e].first;
      std::size_t next = p.folds.size();
      for (std::size_t n : at[static_cast<std::size_t>(v)])
        if (!used[n]) next = n;
      e = next;
    }
    if (loop.size() >= 3) loops[comp[static_cast<std::size_t>(p.folds[e0].first)]].push_back(std::move(loop));
  }
  return loops;
}

/// Per component (indexed by its representative vertex), its genus: the glued sheets are closed
/// (every edge on two triangles, E = 3F/2), so V - E + F = V - F/2 = 2 - 2 genus.
std::vector<long> component_genus(const Paneling& p, const std::vector<int>& comp) {
  std::vector<long> twice_chi(p.vertex_count(), 0);
  for (std::size_t v = 0; v < comp.size(); ++v) twice_chi[static_cast<std::size_t>(comp[v])] += 2;
  for (const auto& tri : p.triangles) --twice_chi[static_cast<std::size_t>(comp[static_cast<std::size_t>(tri[0])])];
  for (long& c : twice_chi) c = (4 - c) / 4;
  return twice_chi;
}

}  // namespace

ComponentTilt most_compact_tilt(const std::vector<std::vector<Eigen::Vector2d>>& loops, const ComponentTiltOptions& o) {
  std::vector<double> areas;
  for (const auto& loop : loops) areas.push_back(std::abs(signed_area(loop)));
  double best_tilt = 0, best_direction = 90, best = compactness(loops, areas, Eigen::Vector2d::Zero());
  double step = o.step_degrees, tilt_lo = 0, tilt_hi = o.max_tilt_degrees, dir_lo = 0, dir_hi = 180;
  for (int round = 0; round < 3; ++round) {
    for (double tilt = tilt_lo; tilt <= tilt_hi + 1e-9; tilt += step)
      for (double dir = dir_lo; dir < dir_hi - 1e-9; dir += step)
        if (const double j = compactness(loops, areas, gradient_of(tilt, dir)); j > best)
          best = j, best_tilt = tilt, best_direction = dir;
    tilt_lo = std::max(0.0, best_tilt - step), tilt_hi = std::min(o.max_tilt_degrees, best_tilt + step);
    dir_lo = best_direction - step, dir_hi = best_direction + step, step /= 10;
  }
  ComponentTilt out;
  out.tilt_degrees = best_tilt;
  out.gradient = gradient_of(best_tilt, best_direction);
  if (out.gradient.y() < 0 || (out.gradient.y() == 0 && out.gradient.x() < 0)) out.gradient = -out.gradient;
  double length = 0;
  for (const auto& loop : loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const double l = (loop[(i + 1) % loop.size()] - loop[i]).norm();
      out.centre += l * (loop[i] + loop[(i + 1) % loop.size()]) / 2, length += l;
    }
  if (length > 0) out.centre /= length;
  return out;
}

std::vector<ComponentTilt> ring_tilts(const PlanarTriangulation& t, const Paneling& p, const std::vector<double>& embedding,
                                      const ComponentTiltOptions& o) {
  const std::vector<int> comp = surface_operators::surface_components(p);
  const std::vector<long> genus = component_genus(p, comp);
  const std::vector<double> area = surface_operators::vertex_areas(t, p);
  std::vector<ComponentTilt> out(p.vertex_count());
  for (const auto& [c, loops] : fold_loops(t, p, comp)) {
    if (genus[static_cast<std::size_t>(c)] > 1 || loops.size() < 2) continue;
    ComponentTilt tilt = most_compact_tilt(loops, o);
    // The mirror image that agrees with the layers: embedding and depth correlated, not against.
    double sum_a = 0, sum_e = 0, cov = 0, var_e = 0, var_d = 0;
    for (std::size_t v = 0; v < out.size(); ++v)
      if (comp[v] == c) sum_a += area[v], sum_e += area[v] * embedding[v];
    for (std::size_t v = 0; v < out.size(); ++v)
      if (comp[v] == c) {
        const double e = embedding[v] - sum_e / sum_a, d = tilt.depth(surface_operators::position(t, p, static_cast<int>(v)));
        cov += area[v] * e * d, var_e += area[v] * e * e, var_d += area[v] * d * d;
      }
    if (cov < -1e-3 * std::sqrt(var_e * var_d)) tilt.gradient = -tilt.gradient;
    for (std::size_t v = 0; v < out.size(); ++v)
      if (comp[v] == c) out[v] = tilt;
  }
  return out;
}

}  // namespace inkshape::core
