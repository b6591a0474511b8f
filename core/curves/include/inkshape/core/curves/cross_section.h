#pragma once

#include <vector>

#include <Eigen/Core>

namespace inkshape::core {

/// A star-shaped cross-section (seed §5.1.3): its radius r(theta) from the curve at `samples`
/// angles theta_k = 2 pi k / samples, measured in the Bishop frame from b1 toward b2.
struct CrossSection {
  std::vector<double> radius;
  friend bool operator==(const CrossSection&, const CrossSection&) = default;
};

/// The section of a closed outline drawn on the plane normal to the curve, in that plane's Bishop
/// coordinates (b1, b2; the curve point at the origin). The outline must be star-shaped with
/// respect to the origin: every ray from it meets the outline once. As a hand draws it: an outline
/// that runs on past its start is cut after one turn, one that stops short is closed by a chord,
/// and jitter that turns it back by under 3 degrees is dropped (docs/curves.md §5). Throws InvalidInput for fewer
/// than 3 points, an outline that does not go around the curve, or one that a ray meets twice
/// (naming the ray's angle).
CrossSection star_section(const std::vector<Eigen::Vector2d>& outline, int samples = 64);

/// A circle of `radius` (the section a pressure-driven tube has, beyond the seed).
CrossSection circle_section(double radius, int samples = 64);

/// The section fraction u of the way from a to b: their radius functions interpolated (seed
/// §5.1.3). Both must have the same number of samples.
CrossSection interpolate_sections(const CrossSection& a, const CrossSection& b, double u);

/// A section placed along the curve at arc-length fraction `at` in [0, 1].
struct SectionKey {
  double at = 0;
  CrossSection section;
  friend bool operator==(const SectionKey&, const SectionKey&) = default;
};

/// How one section propagates along a curve: scaled linearly from start_scale to end_scale (1 and
/// 1: the same section everywhere; 1 and 0.2: a taper).
struct SectionSpread {
  double start_scale = 1, end_scale = 1;
};

/// The section at each of `fractions` (arc-length fractions along the curve) from the keys (seed
/// §5.1.3): one key propagates along the whole curve as `spread` says; two or more are
/// interpolated between neighbouring keys and held beyond the first and the last. Throws
/// InvalidInput without keys or with keys of different sample counts.
std::vector<CrossSection> sections_along(const std::vector<SectionKey>& keys, const std::vector<double>& fractions,
                                         const SectionSpread& spread = {});

}  // namespace inkshape::core
