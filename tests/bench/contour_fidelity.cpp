// contour_fidelity: how close inkshape's contour surfaces come to the true surfaces of the oracle
// drawings (tests/core/visible_contours.h), for both inflations: the mean distance between the two
// surfaces (their vertices, nearest to nearest, both ways, after the best shift in depth, which a
// drawing cannot tell), over the drawing's width; the time from strokes to mesh; the share of
// triangles with an angle under 20 degrees. Prints a Markdown table. Not a test: a measurement.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "inkshape/core/contour/contour_surface.h"

#include "../core/mesh_angles.h"
#include "../core/visible_contours.h"

namespace {

using namespace inkshape::core;
using namespace inkshape::core::test_oracle;

// Nearest points by a uniform grid, searched ring by ring.
class NearestPoints {
 public:
  NearestPoints(const std::vector<Eigen::Vector3d>& points, double cell) : points_(points), cell_(cell) {
    for (std::size_t i = 0; i < points.size(); ++i) grid_[key(cellof(points[i]))].push_back(i);
  }
  const Eigen::Vector3d& nearest(const Eigen::Vector3d& p) const {
    const Eigen::Vector3i c = cellof(p);
    std::size_t best = 0;
    double d2 = 1e300;
    for (int r = 0; r < 64; ++r) {
      for (int x = -r; x <= r; ++x)
        for (int y = -r; y <= r; ++y)
          for (int z = -r; z <= r; ++z) {
            if (std::max({std::abs(x), std::abs(y), std::abs(z)}) != r) continue;
            const auto it = grid_.find(key(c + Eigen::Vector3i(x, y, z)));
            if (it == grid_.end()) continue;
            for (std::size_t i : it->second)
              if ((points_[i] - p).squaredNorm() < d2) d2 = (points_[i] - p).squaredNorm(), best = i;
          }
      if (d2 < (r * cell_) * (r * cell_)) break;
    }
    return points_[best];
  }

 private:
  Eigen::Vector3i cellof(const Eigen::Vector3d& p) const { return (p / cell_).array().floor().cast<int>(); }
  static long long key(const Eigen::Vector3i& c) {
    return (static_cast<long long>(c.x()) * 73856093LL) ^ (static_cast<long long>(c.y()) * 19349663LL) ^
           (static_cast<long long>(c.z()) * 83492791LL);
  }
  const std::vector<Eigen::Vector3d>& points_;
  double cell_;
  std::unordered_map<long long, std::vector<std::size_t>> grid_;
};

double mean_distance(const std::vector<Eigen::Vector3d>& from, const NearestPoints& to, double dz, double* mean_dz) {
  double sum = 0, shift = 0;
  for (Eigen::Vector3d p : from) {
    p.z() += dz;
    const Eigen::Vector3d& q = to.nearest(p);
    sum += (q - p).norm();
    shift += q.z() - p.z();
  }
  if (mean_dz) *mean_dz = shift / static_cast<double>(from.size());
  return sum / static_cast<double>(from.size());
}

void measure(const char* name, const std::vector<SurfaceMesh>& meshes) {
  const OracleDrawing d = visible_contours(meshes);
  std::vector<Eigen::Vector3d> truth;
  for (const auto& m : meshes) truth.insert(truth.end(), m.p.begin(), m.p.end());
  double lo = 1e300, hi = -1e300;
  for (const auto& p : truth) lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
  const double width = hi - lo;
  const NearestPoints near_truth(truth, 0.05);
  std::printf("| %s |", name);
  for (ContourInflation inflation : {ContourInflation::energy, ContourInflation::mass_spring}) {
    ContourSurfaceOptions o;
    o.inflation = inflation;
    const auto t0 = std::chrono::steady_clock::now();
    const ContourSurface s = build_contour_surface(d.sketch, o);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    double dz = 0, step = 0;
    for (int i = 0; i < 4; ++i) mean_distance(s.mesh.positions, near_truth, dz, &step), dz += step;
    std::vector<Eigen::Vector3d> ours = s.mesh.positions;
    for (auto& p : ours) p.z() += dz;
    const NearestPoints near_ours(ours, 0.05);
    const double both =
        0.5 * (mean_distance(ours, near_truth, 0, nullptr) + mean_distance(truth, near_ours, 0, nullptr));
    std::printf(" %.3f | %.0f ms | %.1f %% |", both / width, ms,
                100 * test_fixtures::share_with_angle_under(s.mesh, 20));
  }
  std::printf("\n");
}

}  // namespace

int main() {
  std::printf(
      "| drawing | energy: distance / width | time | < 20 deg | mass-spring: distance / width | time | < 20 deg |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  measure("ellipsoid", {transformed(ellipsoid(2.0, 1.0, 0.8), rotation_z(20) * rotation_x(30), {0, 0, 0})});
  measure("torus from above", {transformed(torus(1.5, 0.55), rotation_x(0), {0, 0, 0})});
  measure("torus tilted 66 (2 tees, 2 cusps)", {transformed(torus(1.5, 0.55), rotation_x(66), {0, 0, 0})});
  measure("bean", {transformed(bean(1.5, 0.5, 0.9), rotation_x(60) * rotation_y(-60), {0, 0, 0})});
  measure("bigger bean", {transformed(bean(1.95, 0.65, 1.56), rotation_x(70) * rotation_y(-60), {0, 0, 0})});
  measure("two ellipsoids", {transformed(ellipsoid(1.2, 0.8, 0.8), Eigen::Matrix3d::Identity(), {-0.6, 0, 1.0}),
                             transformed(ellipsoid(1.3, 0.9, 0.7), Eigen::Matrix3d::Identity(), {0.9, 0.3, -1.0})});
  measure("body with a leg behind", {transformed(ellipsoid(1.8, 0.8, 0.8), Eigen::Matrix3d::Identity(), {0, 0.4, 0}),
                                     transformed(ellipsoid(0.3, 0.9, 0.3), rotation_z(10), {0.9, -0.6, -0.3})});
}
