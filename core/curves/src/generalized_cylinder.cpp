#include "inkshape/core/curves/generalized_cylinder.h"

#include <cmath>
#include <string>

#include "inkshape/core/curves/bishop_frames.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

void check_sections(const std::vector<Eigen::Vector3d>& backbone, const std::vector<CrossSection>& sections) {
  if (sections.size() != backbone.size())
    throw InvalidInput("a generalized cylinder needs one cross-section per backbone point (" +
                       std::to_string(sections.size()) + " for " + std::to_string(backbone.size()) + ")");
  const std::size_t n = sections.front().radius.size();
  if (n < 3) throw InvalidInput("a cross-section needs at least 3 samples");
  for (const CrossSection& s : sections) {
    if (s.radius.size() != n) throw InvalidInput("cross-sections of different sample counts");
    for (double r : s.radius)
      if (!(r > 0) || !std::isfinite(r)) throw InvalidInput("a cross-section radius must be positive");
  }
}

/// Ring points at `centre` in the plane of (b1, b2), the section scaled by `scale`.
void add_ring(Mesh& m, const Eigen::Vector3d& centre, const BishopFrame& f, const CrossSection& s, double scale) {
  const std::size_t n = s.radius.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double theta = 2 * M_PI * static_cast<double>(k) / static_cast<double>(n);
    m.positions.push_back(centre + scale * s.radius[k] * (std::cos(theta) * f.b1 + std::sin(theta) * f.b2));
  }
}

double mean_radius(const CrossSection& s) {
  double sum = 0;
  for (double r : s.radius) sum += r;
  return sum / static_cast<double>(s.radius.size());
}

/// Quads between consecutive rings of `n` points, and a fan from each end ring to its tip.
void stitch(Mesh& m, std::size_t rings, std::size_t n, std::uint32_t tip0, std::uint32_t tip1) {
  auto at = [n](std::size_t ring, std::size_t k) { return static_cast<std::uint32_t>(ring * n + k % n); };
  for (std::size_t i = 0; i + 1 < rings; ++i)
    for (std::size_t k = 0; k < n; ++k) {
      m.triangles.push_back({at(i, k), at(i + 1, k), at(i + 1, k + 1)});
      m.triangles.push_back({at(i, k), at(i + 1, k + 1), at(i, k + 1)});
    }
  for (std::size_t k = 0; k < n; ++k) {
    m.triangles.push_back({tip0, at(0, k), at(0, k + 1)});
    m.triangles.push_back({tip1, at(rings - 1, k + 1), at(rings - 1, k)});
  }
}

}  // namespace

// seed §5.1.3.
Mesh generalized_cylinder(const std::vector<Eigen::Vector3d>& backbone, const std::vector<CrossSection>& sections,
                          const CylinderOptions& o) {
  const std::vector<BishopFrame> frames = bishop_frames(backbone);
  check_sections(backbone, sections);
  Mesh m;
  const int caps = std::max(o.cap_rings, 0);
  // The start cap's rings (tip side first), the tube, the end cap's rings; on each cap ring the
  // section shrinks as an ellipse's quarter: scale cos(phi), pushed out by depth sin(phi).
  auto cap_ring = [&](std::size_t end, int c, double sign) {
    const double phi = M_PI / 2 * static_cast<double>(c) / (caps + 1);
    const double depth = mean_radius(sections[end]) * std::sin(phi);
    add_ring(m, backbone[end] + sign * depth * frames[end].tangent, frames[end], sections[end], std::cos(phi));
  };
  for (int c = caps; c >= 1; --c) cap_ring(0, c, -1);
  for (std::size_t i = 0; i < backbone.size(); ++i) add_ring(m, backbone[i], frames[i], sections[i], 1);
  for (int c = 1; c <= caps; ++c) cap_ring(backbone.size() - 1, c, 1);
  const std::size_t n = sections.front().radius.size(), rings = m.positions.size() / n;
  const auto tip0 = static_cast<std::uint32_t>(m.positions.size());
  m.positions.push_back(backbone.front() - (caps > 0 ? mean_radius(sections.front()) : 0) * frames.front().tangent);
  m.positions.push_back(backbone.back() + (caps > 0 ? mean_radius(sections.back()) : 0) * frames.back().tangent);
  stitch(m, rings, n, tip0, tip0 + 1);
  // theta turns from b1 to b2 = t x b1: counter-clockwise about the tangent, so the quads above face
  // inward; flip them all when the volume says so.
  if (mesh_volume(m) < 0)
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  compute_vertex_normals(m);
  return m;
}

std::vector<double> arc_length_fractions(const std::vector<Eigen::Vector3d>& p) {
  std::vector<double> s{0};
  for (std::size_t i = 1; i < p.size(); ++i) s.push_back(s.back() + (p[i] - p[i - 1]).norm());
  for (double& x : s) x = s.back() > 0 ? x / s.back() : 0;
  return s;
}

}  // namespace inkshape::core
