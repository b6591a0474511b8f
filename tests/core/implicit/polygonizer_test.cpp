#include "inkshape/core/implicit/polygonizer.h"

#include <cmath>

#include <gtest/gtest.h>

#include "inkshape/core/geometry/mesh_topology.h"

namespace inkshape::core {
namespace {

ScalarField sphere_field(Eigen::Vector3d c, double r) {
  return {[=](const Eigen::Vector3d& x) { return (x - c).norm() - r; },
          [=](const Eigen::Vector3d& x, Eigen::Vector3d& g) {
            g = (x - c).normalized();
            return (x - c).norm() - r;
          }};
}

TEST(Polygonizer, SphereIsAClosedOrientedGenus0ManifoldOnTheSurface) {
  const Eigen::Vector3d seed(1.0, 0.0, 0.0);
  PolygonizeOptions o;
  o.cell_size = 0.1;
  const Polygonization p = polygonize(sphere_field({0, 0, 0}, 1.0), std::span(&seed, 1), o);
  const MeshTopology t = mesh_topology(p.mesh);
  EXPECT_TRUE(t.closed);
  EXPECT_TRUE(t.manifold);
  EXPECT_TRUE(t.oriented);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.components, 1);
  for (std::size_t i = 0; i < p.mesh.positions.size(); ++i) {
    EXPECT_NEAR(p.mesh.positions[i].norm(), 1.0, 1e-3 * o.cell_size);  // the refinement tolerance
    EXPECT_GT(p.mesh.normals[i].dot(p.mesh.positions[i]), 0.999);
  }
  EXPECT_NEAR(mesh_volume(p.mesh), 4.0 / 3.0 * M_PI, 0.05);  // outward: positive volume
  EXPECT_FALSE(p.reached_bounds);
  // Continuation visits the surface's cubes only (~ area / h^2), not the volume.
  EXPECT_LT(p.cells_visited, 4000u);
}

TEST(Polygonizer, TorusHasGenus1) {
  const double big = 1.0, small = 0.35;
  auto f = [=](const Eigen::Vector3d& x) {
    const double q = std::hypot(x.x(), x.y()) - big;
    return std::hypot(q, x.z()) - small;
  };
  ScalarField field{f, [=](const Eigen::Vector3d& x, Eigen::Vector3d& g) {
                      const double h = 1e-6;
                      for (int a = 0; a < 3; ++a) {
                        Eigen::Vector3d e = Eigen::Vector3d::Zero();
                        e[a] = h;
                        g[a] = (f(x + e) - f(x - e)) / (2 * h);
                      }
                      return f(x);
                    }};
  const Eigen::Vector3d seed(big + small, 0, 0);
  PolygonizeOptions o;
  o.cell_size = 0.08;
  const MeshTopology t = mesh_topology(polygonize(field, std::span(&seed, 1), o).mesh);
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_EQ(t.genus, 1);
}

TEST(Polygonizer, AComponentThinnerThanACellIsReportedNotLostSilently) {
  // Two spheres far apart, one of radius 0.3 cells: it is reported as missed at cell 0.1 and
  // meshed at cell 0.01.
  auto f = [](const Eigen::Vector3d& x) {
    return std::min((x - Eigen::Vector3d(0, 0, 0)).norm() - 0.3, (x - Eigen::Vector3d(5, 0, 0)).norm() - 0.03);
  };
  ScalarField field{f, [&](const Eigen::Vector3d& x, Eigen::Vector3d& g) {
                      g = (x.x() > 2.5 ? x - Eigen::Vector3d(5, 0, 0) : x).normalized();
                      return f(x);
                    }};
  const std::vector<Eigen::Vector3d> seeds = {{0.3, 0, 0}, {5.03, 0, 0}};
  PolygonizeOptions o;
  o.cell_size = 0.1;
  const Polygonization coarse = polygonize(field, seeds, o);
  EXPECT_EQ(coarse.missed_seeds, 1u);
  EXPECT_EQ(mesh_topology(coarse.mesh).components, 1);
  o.cell_size = 0.02;
  const Polygonization fine = polygonize(field, seeds, o);
  EXPECT_EQ(fine.missed_seeds, 0u);
  const MeshTopology t = mesh_topology(fine.mesh);
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_EQ(t.components, 2);
}

TEST(Polygonizer, BoundsStopARunawaySurface) {
  // A plane never closes: continuation stops at the box and says so.
  ScalarField plane{[](const Eigen::Vector3d& x) { return x.z(); },
                    [](const Eigen::Vector3d& x, Eigen::Vector3d& g) {
                      g = {0, 0, 1};
                      return x.z();
                    }};
  const Eigen::Vector3d seed(0, 0, 0);
  PolygonizeOptions o;
  o.cell_size = 0.1;
  o.bounds_min = Eigen::Vector3d::Constant(-1);
  o.bounds_max = Eigen::Vector3d::Constant(1);
  const Polygonization p = polygonize(plane, std::span(&seed, 1), o);
  EXPECT_TRUE(p.reached_bounds);
  EXPECT_FALSE(mesh_topology(p.mesh).closed);
}

// The vertices are placed on the surface by several threads: the mesh is the same, bit for bit,
// whatever their number, and every vertex lies on the surface.
TEST(Polygonizer, TheMeshDoesNotDependOnTheThreadCount) {
  const Eigen::Vector3d seed(1.0, 0.0, 0.0);
  PolygonizeOptions o;
  o.cell_size = 0.04;  // enough vertices to be split
  o.threads = 1;
  const Polygonization one = polygonize(sphere_field({0, 0, 0}, 1.0), std::span(&seed, 1), o);
  ASSERT_GT(one.mesh.positions.size(), 8000u);
  for (int threads : {2, 3, 8}) {
    o.threads = threads;
    const Polygonization many = polygonize(sphere_field({0, 0, 0}, 1.0), std::span(&seed, 1), o);
    EXPECT_EQ(many.mesh.positions, one.mesh.positions) << threads;
    EXPECT_EQ(many.mesh.normals, one.mesh.normals) << threads;
    EXPECT_EQ(many.mesh.triangles, one.mesh.triangles) << threads;
    EXPECT_EQ(many.field_evaluations, one.field_evaluations) << threads;
  }
  double worst = 0;
  for (const Eigen::Vector3d& p : one.mesh.positions) worst = std::max(worst, std::abs(p.norm() - 1.0));
  EXPECT_LT(worst, 1e-3 * o.cell_size * 2);
}

}  // namespace
}  // namespace inkshape::core
