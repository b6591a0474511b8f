#include "inkshape/core/implicit/centre_selection.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "growing_fit.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

// Farthest-point order of the zero constraints (spread-out first picks).
std::vector<std::size_t> farthest_point_order(const std::vector<Constraint>& c, const std::vector<std::size_t>& pool,
                                              std::size_t count) {
  std::vector<std::size_t> picked;
  if (pool.empty()) return picked;
  std::vector<double> dist(pool.size(), 1e300);
  std::size_t next = 0;
  for (std::size_t k = 0; k < std::min(count, pool.size()); ++k) {
    picked.push_back(pool[next]);
    const Eigen::Vector3d p = c[pool[next]].position;
    double best = -1;
    for (std::size_t i = 0; i < pool.size(); ++i) {
      dist[i] = std::min(dist[i], (c[pool[i]].position - p).squaredNorm());
      if (dist[i] > best) {
        best = dist[i];
        next = i;
      }
    }
  }
  return picked;
}

}  // namespace

CentreSelection select_centres(const std::vector<Constraint>& c, const std::vector<int>& pairs,
                               const CentreSelectionOptions& o) {
  CentreSelection out;
  out.candidates = c.size();
  std::vector<char> chosen(c.size(), 0);
  std::vector<std::size_t> set;
  auto add = [&](std::size_t i) {
    if (chosen[i]) return;
    chosen[i] = 1;
    set.push_back(i);
    if (pairs[i] >= 0 && !chosen[static_cast<std::size_t>(pairs[i])]) {
      chosen[static_cast<std::size_t>(pairs[i])] = 1;
      set.push_back(static_cast<std::size_t>(pairs[i]));
    }
  };
  std::vector<std::size_t> zeros, singles;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i].value == 0.0) zeros.push_back(i);
    if (pairs[i] < 0) singles.push_back(i);  // unpaired constraints (guidance or depth points) always go in
  }
  for (std::size_t i : singles) add(i);
  for (std::size_t i : farthest_point_order(c, zeros, o.initial_centres / 2)) add(i);

  // Each round adds to the last round's factorization (growing_fit.h), whose room grows up to the
  // most the selection takes: every single, and max_centres with one round's batch past it.
  GrowingFit fit(c, std::min(c.size(), singles.size() + o.max_centres + o.batch));
  std::size_t fitted = 0;  // set[0, fitted) are in the fit
  while (true) {
    std::vector<Constraint> added;
    added.reserve(set.size() - fitted);
    for (; fitted < set.size(); ++fitted) added.push_back(c[set[fitted]]);
    fit.add(added);
    out.surface = fit.surface();
    ++out.rounds;
    // Error of every candidate as a distance: |f - value| / |grad f|.
    std::vector<std::pair<double, std::size_t>> errors;
    double worst = 0.0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (chosen[i]) continue;
      Eigen::Vector3d g;
      const double f = out.surface.value_and_gradient(c[i].position, g);
      const double e = std::abs(f - c[i].value) / std::max(g.norm(), 1e-9);
      worst = std::max(worst, e);
      if (e > o.tolerance) errors.emplace_back(e, i);
    }
    out.max_error = worst;
    if (errors.empty() || set.size() >= o.max_centres) break;
    const std::size_t take = std::min(errors.size(), o.batch);
    std::partial_sort(errors.begin(), errors.begin() + static_cast<std::ptrdiff_t>(take), errors.end(),
                      [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t k = 0; k < take && set.size() < o.max_centres; ++k) add(errors[k].second);
  }
  return out;
}

void sample_surface_constraints(const Mesh& mesh, double spacing, double plus_offset,
                                const std::function<bool(const Eigen::Vector3d&)>& keep, std::vector<Constraint>& out,
                                std::vector<int>& pairs) {
  // Grid hashing with cells of spacing / sqrt(3): at most one pick per cell, and a pick is
  // refused when an earlier one in the 27 neighbouring cells is closer than the spacing.
  const double cell = spacing;
  auto key = [&](const Eigen::Vector3d& p) {
    const auto i = static_cast<std::int64_t>(std::floor(p.x() / cell)) & 0x1FFFFF;
    const auto j = static_cast<std::int64_t>(std::floor(p.y() / cell)) & 0x1FFFFF;
    const auto k = static_cast<std::int64_t>(std::floor(p.z() / cell)) & 0x1FFFFF;
    return (static_cast<std::uint64_t>(i) << 42) | (static_cast<std::uint64_t>(j) << 21) |
           static_cast<std::uint64_t>(k);
  };
  std::unordered_multimap<std::uint64_t, Eigen::Vector3d> picks;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const Eigen::Vector3d& p = mesh.positions[v];
    if (!keep(p)) continue;
    bool near = false;
    const Eigen::Vector3d g(std::floor(p.x() / cell), std::floor(p.y() / cell), std::floor(p.z() / cell));
    for (int dz = -1; dz <= 1 && !near; ++dz)
      for (int dy = -1; dy <= 1 && !near; ++dy)
        for (int dx = -1; dx <= 1 && !near; ++dx) {
          const Eigen::Vector3d q = (g + Eigen::Vector3d(dx, dy, dz) + Eigen::Vector3d::Constant(0.5)) * cell;
          auto [a, b] = picks.equal_range(key(q));
          for (auto it = a; it != b; ++it)
            if ((it->second - p).squaredNorm() < spacing * spacing) near = true;
        }
    if (near) continue;
    picks.emplace(key(p), p);
    const int zero = static_cast<int>(out.size());
    out.push_back({p, 0.0});
    out.push_back({p + plus_offset * mesh.normals[v], 1.0});
    pairs.push_back(zero + 1);
    pairs.push_back(zero);
  }
}

}  // namespace inkshape::core
