#pragma once

// More known surfaces for the contour oracle (visible_contours.h): a capsule, a teardrop, a genus-2
// surface (two tori fused, polygonized from their implicit), and the scenes the fidelity sweep
// draws (tests/bench/contour_fidelity.cpp): tori at every tilt, beans from several sides,
// ellipsoids, bodies with legs behind and in front, chains of three.
#include <string>
#include <vector>

#include "fidelity_measures.h"
#include "visible_contours.h"

namespace inkshape::core::test_oracle {

/// A capsule along x: a cylinder of radius r and half-length h between two hemispheres (the middle
/// half of the rings on the cylinder, a quarter on each cap).
SurfaceMesh capsule(double h, double r, int nt = 160, int np = 160);

/// A teardrop along x: a surface of revolution whose radius swells near one end and narrows to a
/// round tip at the other.
SurfaceMesh teardrop(double length, double radius, int nt = 160, int np = 120);

/// A surface of genus 2: two tori (R, r) side by side along x, fused where their tubes meet at the
/// middle (a smooth minimum of their fields), polygonized finely.
SurfaceMesh double_torus(double R = 1.0, double r = 0.38);

/// One drawing of the sweep: its surfaces and the topology they have (genus -1: a torus's, as its
/// drawing shows it: see expected_genus).
struct OracleScene {
  std::string name;
  std::vector<SurfaceMesh> meshes;
  int genus = 0, components = 1;
};

/// The genus a drawing of the scene can give: a torus's hole shows as two loops or as tees; nearly
/// edge-on only two cusps are left of it and the completion folds a sphere over.
int expected_genus(const OracleScene& s, const OracleDrawing& d);

/// The fidelity sweep (contour-fidelity issue): at least 30 true visible contours of known surfaces.
std::vector<OracleScene> fidelity_scenes();

/// The scene of `scenes` named `name`; throws std::invalid_argument when there is none.
const OracleScene& scene_named(const std::vector<OracleScene>& scenes, const std::string& name);

/// The scene mirrored in depth (z -> -z), each surface still oriented outward.
OracleScene mirrored_in_depth(const OracleScene& scene);

/// Whether the scene mirrored in depth draws the same as `drawing`: neither drawing has a tee or a
/// cusp, so each shows the whole contour generator, which the mirror leaves where it was. Such a
/// drawing does not tell which of the two it is (as it does not tell the depth shift), and the
/// fidelity sweep measures against the nearer.
bool mirror_draws_the_same(const OracleScene& scene, const OracleDrawing& drawing);

/// How far `ours` lies from the scene's true surfaces (fidelity_measures.h), over the truth's width.
fidelity::SurfaceDistance distance_to_truth(const std::vector<Eigen::Vector3d>& ours, const OracleScene& scene);

}  // namespace inkshape::core::test_oracle
