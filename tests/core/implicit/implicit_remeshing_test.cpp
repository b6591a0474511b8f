#include "inkshape/core/implicit/implicit_remeshing.h"

#include <cmath>

#include <gtest/gtest.h>

#include "inkshape/core/geometry/mesh_topology.h"

#include "core/mesh_angles.h"

namespace inkshape::core {
namespace {

/// An ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 - 1 scaled to be about a distance near the surface.
ScalarField ellipsoid(double a, double b, double c) {
  auto value = [=](const Eigen::Vector3d& p) {
    return std::sqrt(p.x() * p.x() / (a * a) + p.y() * p.y() / (b * b) + p.z() * p.z() / (c * c)) - 1.0;
  };
  auto value_and_gradient = [=](const Eigen::Vector3d& p, Eigen::Vector3d& g) {
    const double r = std::sqrt(p.x() * p.x() / (a * a) + p.y() * p.y() / (b * b) + p.z() * p.z() / (c * c));
    g = Eigen::Vector3d(p.x() / (a * a), p.y() / (b * b), p.z() / (c * c)) / std::max(r, 1e-12);
    return r - 1.0;
  };
  return {value, value_and_gradient};
}

/// A torus of radii R and r about z.
ScalarField torus(double R, double r) {
  auto value_and_gradient = [=](const Eigen::Vector3d& p, Eigen::Vector3d& g) {
    const double q = std::hypot(p.x(), p.y());
    const double d = std::hypot(q - R, p.z());
    const double s = std::max(q, 1e-12), t = std::max(d, 1e-12);
    g = Eigen::Vector3d((q - R) / t * p.x() / s, (q - R) / t * p.y() / s, p.z() / t);
    return d - r;
  };
  return {[=](const Eigen::Vector3d& p) {
            Eigen::Vector3d g;
            return value_and_gradient(p, g);
          },
          value_and_gradient};
}

Mesh polygonized(const ScalarField& f, const Eigen::Vector3d& seed, double cell) {
  PolygonizeOptions o;
  o.cell_size = cell;
  const std::vector<Eigen::Vector3d> seeds{seed};
  return polygonize(f, seeds, o).mesh;
}

double worst_distance(const Mesh& m, const ScalarField& f) {
  double worst = 0;
  for (const Eigen::Vector3d& p : m.positions) {
    Eigen::Vector3d g;
    worst = std::max(worst, std::abs(f.value_and_gradient(p, g)) / g.norm());
  }
  return worst;
}

double mean_edge(const Mesh& m, const std::function<bool(const Eigen::Vector3d&)>& where) {
  double sum = 0;
  int n = 0;
  for (const auto& t : m.triangles)
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d& a = m.positions[t[c]];
      const Eigen::Vector3d& b = m.positions[t[(c + 1) % 3]];
      if (where(0.5 * (a + b))) sum += (a - b).norm(), ++n;
    }
  return n ? sum / n : 0.0;
}

TEST(ImplicitRemeshing, SliversBecomeWellShapedTrianglesOnTheSurface) {
  const ScalarField f = ellipsoid(1.0, 0.8, 0.6);
  const Mesh input = polygonized(f, {1, 0, 0}, 0.1);
  ASSERT_GT(test_fixtures::share_with_angle_under(input, 20), 0.2);  // the Kuhn tetrahedra's slivers
  ImplicitRemeshOptions o;
  o.min_edge = 0.02;
  o.max_edge = 0.3;
  o.max_error = 0.002;
  const ImplicitRemeshing r = remesh_on_implicit(input, f, o);
  ASSERT_TRUE(r.remeshed);
  const MeshTopology t = mesh_topology(r.mesh);
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.genus, 0);
  EXPECT_GT(mesh_volume(r.mesh), 0.0);  // still facing out
  EXPECT_LE(test_fixtures::share_with_angle_under(r.mesh, 20), 0.01);
  EXPECT_EQ(test_fixtures::share_with_angle_under(r.mesh, 5), 0.0);
  EXPECT_LT(worst_distance(r.mesh, f), 1e-6);
  EXPECT_LT(r.mesh.triangles.size(), input.triangles.size());
  ASSERT_EQ(r.mesh.normals.size(), r.mesh.positions.size());
  for (std::size_t i = 0; i < r.mesh.positions.size(); i += 17) {
    Eigen::Vector3d g;
    f.value_and_gradient(r.mesh.positions[i], g);
    EXPECT_NEAR(r.mesh.normals[i].dot(g.normalized()), 1.0, 1e-9);
  }
}

TEST(ImplicitRemeshing, EdgesFollowTheCurvature) {
  // A cigar: tight curvature at its tips, flat along its sides.
  const ScalarField f = ellipsoid(2.0, 0.5, 0.5);
  ImplicitRemeshOptions o;
  o.min_edge = 0.01;
  o.max_edge = 0.5;
  o.max_error = 0.002;
  const Mesh m = remesh_on_implicit(polygonized(f, {2, 0, 0}, 0.08), f, o).mesh;
  const double tips = mean_edge(m, [](const Eigen::Vector3d& p) { return std::abs(p.x()) > 1.9; });
  const double sides = mean_edge(m, [](const Eigen::Vector3d& p) { return std::abs(p.x()) < 0.5; });
  EXPECT_GT(sides, 1.3 * tips) << "sides " << sides << " tips " << tips;
  // sqrt(6 e / k): the tips' curvature 1/0.125 = 8 asks for about 0.039.
  EXPECT_NEAR(tips, std::sqrt(6 * 0.002 / 8.0), 0.02);
}

TEST(ImplicitRemeshing, TheTopologyIsKept) {
  const ScalarField f = torus(1.0, 0.35);
  ImplicitRemeshOptions o;
  o.min_edge = 0.02;
  o.max_edge = 0.3;
  o.max_error = 0.003;
  const ImplicitRemeshing r = remesh_on_implicit(polygonized(f, {1.35, 0, 0}, 0.08), f, o);
  ASSERT_TRUE(r.remeshed);
  const MeshTopology t = mesh_topology(r.mesh);
  EXPECT_TRUE(t.closed && t.manifold);
  EXPECT_EQ(t.genus, 1);
  EXPECT_LE(test_fixtures::share_with_angle_under(r.mesh, 20), 0.01);
}

TEST(ImplicitRemeshing, ChordsAreCompensatedWithinTheBound) {
  const ScalarField f = ellipsoid(1.0, 1.0, 1.0);
  ImplicitRemeshOptions o;
  o.min_edge = 0.1;
  o.max_edge = 0.3;
  o.max_error = 0.01;
  const Mesh exact = remesh_on_implicit(polygonized(f, {1, 0, 0}, 0.15), f, o).mesh;
  o.max_offset = 0.004;
  const Mesh out = remesh_on_implicit(polygonized(f, {1, 0, 0}, 0.15), f, o).mesh;
  EXPECT_LE(worst_distance(out, f), 0.004 + 1e-9);
  // The inscribed mesh is smaller than the unit sphere; the compensated one is closer to it.
  const double sphere = 4.0 / 3.0 * M_PI;
  EXPECT_LT(mesh_volume(exact), sphere);
  EXPECT_LT(std::abs(mesh_volume(out) - sphere), std::abs(mesh_volume(exact) - sphere));
}

TEST(ImplicitRemeshing, AnOpenInputIsReturnedAsItIs) {
  const ScalarField f = ellipsoid(1.0, 1.0, 1.0);
  Mesh open = polygonized(f, {1, 0, 0}, 0.2);
  open.triangles.pop_back();
  const ImplicitRemeshing r = remesh_on_implicit(open, f, {});
  EXPECT_FALSE(r.remeshed);
  EXPECT_EQ(r.mesh.triangles.size(), open.triangles.size());
}

// A sizing that asks for more triangles than the budget stops splitting there, and says so.
TEST(ImplicitRemeshing, SplittingStopsAtTheTriangleBudget) {
  const ScalarField f = ellipsoid(1.0, 1.0, 1.0);
  const Mesh coarse = polygonized(f, {1, 0, 0}, 0.5);
  ImplicitRemeshOptions o;
  o.min_edge = o.max_edge = 0.01;  // about 100,000 triangles' worth on the unit sphere
  o.iterations = 1;
  o.max_triangles = 5000;
  const ImplicitRemeshing r = remesh_on_implicit(coarse, f, o);
  ASSERT_TRUE(r.remeshed);
  EXPECT_TRUE(r.capped);
  EXPECT_LE(r.mesh.triangles.size(), 5000u + 2);
  EXPECT_FALSE(remesh_on_implicit(coarse, f, {}).capped);
}

// Closed but not a manifold, or not oriented: refused as well, never half-built.
TEST(ImplicitRemeshing, AFlippedFaceOrAPinchedVertexIsReturnedAsItIs) {
  const ScalarField f = ellipsoid(1.0, 1.0, 1.0);
  Mesh flipped = polygonized(f, {1, 0, 0}, 0.2);
  std::swap(flipped.triangles[3][0], flipped.triangles[3][1]);
  EXPECT_FALSE(remesh_on_implicit(flipped, f, {}).remeshed);

  // Two spheres sharing one vertex: closed, every edge on two faces, but the vertex has two fans.
  Mesh a = polygonized(f, {1, 0, 0}, 0.3);
  Mesh pinched = a;
  const std::uint32_t shift = static_cast<std::uint32_t>(a.positions.size());
  for (std::size_t i = 1; i < a.positions.size(); ++i) pinched.positions.push_back(a.positions[i] + a.positions[0]);
  for (auto t : a.triangles) {
    for (auto& i : t) i = i == 0 ? 0 : i + shift - 1;  // the copy's vertex 0 is the original's
    pinched.triangles.push_back(t);
  }
  pinched.normals.clear();
  EXPECT_FALSE(remesh_on_implicit(pinched, f, {}).remeshed);
}

}  // namespace
}  // namespace inkshape::core
