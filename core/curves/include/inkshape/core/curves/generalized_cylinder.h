#pragma once

#include <vector>

#include <Eigen/Core>

#include "inkshape/core/curves/cross_section.h"
#include "inkshape/core/geometry/mesh.h"

namespace inkshape::core {

struct CylinderOptions {
  /// Rings beyond each end that close the tube as a half ellipsoid (as deep as the end section is
  /// wide on average); 0 closes it with a flat fan.
  int cap_rings = 6;
};

/// A generalized cylinder along a backbone (seed §5.1.3): at backbone point i, with Bishop frame
/// (t, b1, b2), the ring of points P_i + r_i(theta) (cos theta b1 + sin theta b2) over the
/// section's sample angles; rings joined by quads cut in two, the ends capped. The mesh is closed,
/// oriented outward and of genus 0 (in world units, with vertex normals). `sections` has one per
/// backbone point (sections_along). Throws InvalidInput for a backbone the Bishop frames refuse,
/// a section count that does not match, sections of fewer than 3 samples or of different counts,
/// or a radius that is not positive.
Mesh generalized_cylinder(const std::vector<Eigen::Vector3d>& backbone, const std::vector<CrossSection>& sections,
                          const CylinderOptions& options = {});

/// The arc-length fraction of each point of a polyline: 0 at the first, 1 at the last.
std::vector<double> arc_length_fractions(const std::vector<Eigen::Vector3d>& polyline);

}  // namespace inkshape::core
