#include "oracle_surfaces.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "inkshape/core/implicit/polygonizer.h"

namespace inkshape::core::test_oracle {

SurfaceMesh capsule(double h, double r, int nt, int np) {
  return sphere_like(
      [=](double t, double f) {
        const double u = f / (M_PI / 2);  // -1 .. 1 from pole to pole
        double x = h * u / 0.5, rho = r;
        if (std::abs(u) > 0.5) {
          const double a = (std::abs(u) - 0.5) / 0.5 * M_PI / 2;
          x = std::copysign(h + r * std::sin(a), u);
          rho = r * std::cos(a);
        }
        return Eigen::Vector3d(x, rho * std::cos(t), rho * std::sin(t));
      },
      nt, np);
}

SurfaceMesh teardrop(double length, double radius, int nt, int np) {
  return sphere_like(
      [=](double t, double f) {
        const double rho = radius * std::cos(f) * (1 - 0.55 * std::sin(f));
        return Eigen::Vector3d(length * std::sin(f), rho * std::cos(t), rho * std::sin(t));
      },
      nt, np);
}

SurfaceMesh double_torus(double R, double r) {
  auto torus_field = [=](const Eigen::Vector3d& p, double cx) {
    const double q = std::hypot(p.x() - cx, p.y()) - R;
    return q * q + p.z() * p.z() - r * r;
  };
  const double k = 0.04;
  ScalarField f;
  f.value = [=](const Eigen::Vector3d& p) {
    const double a = torus_field(p, -R), b = torus_field(p, R);
    return -k * std::log(std::exp(-a / k) + std::exp(-b / k));
  };
  f.value_and_gradient = [=](const Eigen::Vector3d& p, Eigen::Vector3d& g) {
    const double h = 1e-6;
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[i] = h;
      g[i] = (f.value(p + d) - f.value(p - d)) / (2 * h);
    }
    return f.value(p);
  };
  PolygonizeOptions o;
  o.cell_size = 0.025;
  const std::vector<Eigen::Vector3d> seeds{{-2 * R - r, 0, 0}, {2 * R + r, 0, 0}};  // on the surface
  const Mesh m = polygonize(f, seeds, o).mesh;
  SurfaceMesh s;
  s.p = m.positions;
  for (const auto& t : m.triangles)
    s.t.push_back({static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2])});
  compute_normals(s);
  return s;
}

int expected_genus(const OracleScene& s, const OracleDrawing& d) {
  if (s.genus >= 0) return s.genus;
  return d.tees > 0 || d.cusps == 0 ? 1 : 0;
}

std::vector<OracleScene> fidelity_scenes() {
  std::vector<OracleScene> s;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  // Tori: genus -1, for "as the drawing shows it": 1 while the hole shows (two loops, or tees),
  // 0 once only two cusps are left of it (nearly edge-on, Figure 3.22).
  for (double tilt : {0.0, 20.0, 40.0, 50.0, 64.0, 66.0, 70.0, 72.0, 75.0, 80.0})
    s.push_back({"torus tilted " + std::to_string(static_cast<int>(tilt)),
                 {transformed(torus(1.5, 0.55), rotation_x(tilt), {0, 0, 0})},
                 -1,
                 1});
  s.push_back({"torus tilted 66, turned 30",
               {transformed(torus(1.5, 0.55), rotation_z(30) * rotation_x(66), {0, 0, 0})},
               -1,
               1});
  s.push_back({"thin torus tilted 70", {transformed(torus(1.5, 0.45), rotation_x(70), {0, 0, 0})}, -1, 1});
  for (const auto& [rx, ry] :
       {std::pair{60.0, -60.0}, {50.0, 60.0}, {70.0, -45.0}, {60.0, 45.0}, {55.0, -50.0}, {65.0, 50.0}})
    s.push_back({"bean " + std::to_string(static_cast<int>(rx)) + "/" + std::to_string(static_cast<int>(ry)),
                 {transformed(bean(1.5, 0.5, 0.9), rotation_x(rx) * rotation_y(ry), {0, 0, 0})}});
  s.push_back({"bigger bean", {transformed(bean(1.95, 0.65, 1.56), rotation_x(70) * rotation_y(-60), {0, 0, 0})}});
  s.push_back({"ellipsoid", {transformed(ellipsoid(2.0, 1.0, 0.8), rotation_z(20) * rotation_x(30), {0, 0, 0})}});
  s.push_back({"ellipsoid long", {transformed(ellipsoid(2.2, 0.7, 0.7), rotation_z(-15), {0, 0, 0})}});
  s.push_back({"ellipsoid flat", {transformed(ellipsoid(1.6, 1.2, 0.5), rotation_x(20), {0, 0, 0})}});
  s.push_back({"two ellipsoids",
               {transformed(ellipsoid(1.2, 0.8, 0.8), I, {-0.6, 0, 1.0}),
                transformed(ellipsoid(1.3, 0.9, 0.7), I, {0.9, 0.3, -1.0})},
               0,
               2});
  // Limbs just clear of the body (the drawing cannot tell how far; a limb through the body would be
  // a crease, not a contour drawing).
  s.push_back({"body with a leg behind",
               {transformed(ellipsoid(1.8, 0.8, 0.8), I, {0, 0.4, 0}),
                transformed(ellipsoid(0.3, 0.9, 0.3), rotation_z(10), {0.9, -0.6, -1.0})},
               0,
               2});
  s.push_back({"body with legs behind and in front",
               {transformed(ellipsoid(1.8, 0.8, 0.8), I, {0, 0.4, 0}),
                transformed(ellipsoid(0.3, 0.9, 0.3), rotation_z(10), {0.9, -0.6, -1.0}),
                transformed(ellipsoid(0.3, 0.9, 0.3), rotation_z(-10), {-0.9, -0.6, 1.0})},
               0,
               3});
  for (double ry : {10.0, 25.0})
    s.push_back(
        {"chain of three, turned " + std::to_string(static_cast<int>(ry)),
         {transformed(ellipsoid(0.9, 0.7, 0.6), rotation_y(ry), rotation_y(ry) * Eigen::Vector3d(-1.5, 0, -1.3)),
          transformed(ellipsoid(0.9, 0.7, 0.6), rotation_y(ry), rotation_y(ry) * Eigen::Vector3d(0, 0.2, 0)),
          transformed(ellipsoid(0.9, 0.7, 0.6), rotation_y(ry), rotation_y(ry) * Eigen::Vector3d(1.5, 0, 1.3))},
         0,
         3});
  const SurfaceMesh g2 = double_torus();
  s.push_back({"genus 2 from above", {transformed(g2, rotation_z(10), {0, 0, 0})}, 2, 1});
  s.push_back({"genus 2 tilted 40", {transformed(g2, rotation_x(40) * rotation_z(10), {0, 0, 0})}, 2, 1});
  s.push_back({"capsule", {transformed(capsule(1.2, 0.6), rotation_z(20), {0, 0, 0})}});
  s.push_back({"capsule turned", {transformed(capsule(1.2, 0.6), rotation_y(40) * rotation_z(-25), {0, 0, 0})}});
  s.push_back({"teardrop", {transformed(teardrop(1.8, 0.9), rotation_z(15), {0, 0, 0})}});
  s.push_back({"teardrop turned", {transformed(teardrop(1.8, 0.9), rotation_y(35) * rotation_z(160), {0, 0, 0})}});
  return s;
}

const OracleScene& scene_named(const std::vector<OracleScene>& scenes, const std::string& name) {
  for (const OracleScene& s : scenes)
    if (s.name == name) return s;
  throw std::invalid_argument("no sweep drawing named '" + name + "'");
}

OracleScene mirrored_in_depth(const OracleScene& scene) {
  OracleScene out = scene;
  for (SurfaceMesh& m : out.meshes) {
    for (auto& q : m.p) q.z() = -q.z();
    for (auto& n : m.n) n.z() = -n.z();
    for (auto& t : m.t) std::swap(t[1], t[2]);
  }
  return out;
}

bool mirror_draws_the_same(const OracleScene& scene, const OracleDrawing& drawing) {
  if (drawing.tees != 0 || drawing.cusps != 0) return false;
  const OracleDrawing m = visible_contours(mirrored_in_depth(scene).meshes);
  return m.tees == 0 && m.cusps == 0;
}

fidelity::SurfaceDistance distance_to_truth(const std::vector<Eigen::Vector3d>& ours, const OracleScene& scene) {
  std::vector<Eigen::Vector3d> truth;
  for (const auto& m : scene.meshes) truth.insert(truth.end(), m.p.begin(), m.p.end());
  double lo = 1e300, hi = -1e300;
  for (const auto& q : truth) lo = std::min(lo, q.x()), hi = std::max(hi, q.x());
  return fidelity::surface_distance(ours, truth, hi - lo);
}

}  // namespace inkshape::core::test_oracle
