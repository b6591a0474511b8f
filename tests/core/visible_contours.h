#pragma once

// An independent oracle for figural completion: the visible-contour drawing of a known smooth
// surface, computed from a dense mesh (not from anything the completion code uses). Contour
// generators are the zero set of n . v on the mesh (interpolated per triangle), visibility is a
// ray cast from the eye against every triangle, each visible run becomes a stroke oriented with
// the surface on its left as the user sees it, and each run's ends are classified: a T-junction
// when another visible contour passes there, otherwise a cusp.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "inkshape/core/sketch/sketch.h"

namespace inkshape::core::test_oracle {

struct SurfaceMesh {
  std::vector<Eigen::Vector3d> p, n;
  std::vector<std::array<int, 3>> t;
};

/// A closed parametric surface on a (u, v) grid periodic in both (u along, v around); `f` maps
/// (u, v) in [0, 2pi)^2 to a point. Poles are handled by the caller's parametrization (v in (0, pi)
/// for spheres uses pole caps: see ellipsoid()).
SurfaceMesh torus_like(const std::function<Eigen::Vector3d(double, double)>& f, int nu, int nv);

/// A sphere-like surface: f(theta, phi) with phi in [-pi/2, pi/2], theta around; poles are vertices.
SurfaceMesh sphere_like(const std::function<Eigen::Vector3d(double, double)>& f, int nt, int np);

/// Area-weighted vertex normals, oriented outward (flipped as a whole if the volume is negative).
void compute_normals(SurfaceMesh& m);

/// The mesh turned by r and moved by t.
SurfaceMesh transformed(SurfaceMesh m, const Eigen::Matrix3d& r, const Eigen::Vector3d& t);

struct OracleDrawing {
  Sketch sketch;
  int tees = 0, cusps = 0;
  /// The hidden parts of the contour generators (canvas pixels, unoriented), for comparing with a
  /// completion.
  std::vector<std::vector<Eigen::Vector2d>> hidden;
  /// Empty for a generic view; else why the view is at (or near) a visual event, where features
  /// are closer than a person can draw them apart (junctions within 20 px, a cusp 15 px from another
  /// contour, a T whose stem meets the occluding contour within 20 degrees of tangent, a hidden gap
  /// under 10 px).
  std::string degenerate;
};

/// The visible contours of the meshes seen orthographically along -z, on a 1024 x 768 canvas with
/// the design's mapping (6 world units across, y up in the world, down on the canvas).
OracleDrawing visible_contours(const std::vector<SurfaceMesh>& meshes);

/// Rotations by `deg` degrees about the world axes.
Eigen::Matrix3d rotation_x(double deg);
Eigen::Matrix3d rotation_y(double deg);
Eigen::Matrix3d rotation_z(double deg);

/// The ellipsoid with semi-axes a, b, c along x, y, z.
SurfaceMesh ellipsoid(double a, double b, double c, int nt = 160, int np = 80);

/// The torus about z with tube centre radius R and tube radius r.
SurfaceMesh torus(double R, double r, int nu = 240, int nv = 120);

/// A bean: an elongated ellipsoid bent around a circle (a kidney shape).
SurfaceMesh bean(double length, double radius, double bend_radius, int nt = 160, int np = 120);

}  // namespace inkshape::core::test_oracle
