#pragma once

// The contour drawings every contour test runs on: the oracle's drawings of known surfaces
// (visible_contours.h) and the corpus's, each with the topology of its true surface.
#include <string>
#include <vector>

#include "blob_fixtures.h"
#include "visible_contours.h"

namespace inkshape::core::test_fixtures {

struct ContourDrawing {
  std::string name;
  Sketch sketch;
  int genus = 0, components = 1;
};

inline std::vector<ContourDrawing> named_contour_drawings() {
  using namespace test_oracle;
  std::vector<ContourDrawing> d;
  auto oracle = [&](const std::string& name, const std::vector<SurfaceMesh>& meshes, int genus, int components) {
    d.push_back({name, visible_contours(meshes).sketch, genus, components});
  };
  oracle("ellipsoid", {transformed(ellipsoid(2.0, 1.0, 0.8), rotation_z(20) * rotation_x(30), {0, 0, 0})}, 0, 1);
  oracle("torus_0", {transformed(torus(1.5, 0.55), rotation_x(0), {0, 0, 0})}, 1, 1);
  oracle("torus_66", {transformed(torus(1.5, 0.55), rotation_x(66), {0, 0, 0})}, 1, 1);
  // Nearly edge-on the hole is hidden: one fold between two cusps, a sphere folded over (Figure 3.22).
  oracle("torus_78", {transformed(torus(1.5, 0.55), rotation_x(78), {0, 0, 0})}, 0, 1);
  oracle("bean", {transformed(bean(1.5, 0.5, 0.9), rotation_x(60) * rotation_y(-60), {0, 0, 0})}, 0, 1);
  oracle("bean_mirrored", {transformed(bean(1.5, 0.5, 0.9), rotation_x(50) * rotation_y(60), {0, 0, 0})}, 0, 1);
  oracle("bean_bigger", {transformed(bean(1.95, 0.65, 1.56), rotation_x(70) * rotation_y(-60), {0, 0, 0})}, 0, 1);
  oracle("two_ellipsoids",
         {transformed(ellipsoid(1.2, 0.8, 0.8), Eigen::Matrix3d::Identity(), {-0.6, 0, 1.0}),
          transformed(ellipsoid(1.3, 0.9, 0.7), Eigen::Matrix3d::Identity(), {0.9, 0.3, -1.0})},
         0, 2);
  oracle("body_with_leg",
         {transformed(ellipsoid(1.8, 0.8, 0.8), Eigen::Matrix3d::Identity(), {0, 0.4, 0}),
          transformed(ellipsoid(0.3, 0.9, 0.3), rotation_z(10), {0.9, -0.6, -0.3})},
         0, 2);
  for (const auto& [name, genus, components] : {std::tuple{"circle", 0, 1}, {"cigar", 0, 1}, {"torus", 1, 1},
                                                {"two_blobs", 0, 2}, {"bean", 0, 1}, {"cross", 0, 2}})
    d.push_back({std::string("corpus ") + name, sketch(name), genus, components});
  return d;
}

}  // namespace inkshape::core::test_fixtures
