#include "inkshape/host/daemon/curve_overlay.h"

#include <algorithm>
#include <cmath>

#include "inkshape/core/curves/bishop_frames.h"
#include "inkshape/core/curves/epipolar_lines.h"
#include "inkshape/core/scene/curve_parts.h"

namespace inkshape::host {

namespace {

std::array<float, 2> px(const Eigen::Vector2d& p) { return {static_cast<float>(p.x()), static_cast<float>(p.y())}; }

/// The part of line `l` inside the canvas (Liang-Barsky), or nothing when it misses it.
std::optional<std::array<Eigen::Vector2d, 2>> clipped(const core::EpipolarLine& l, const core::Canvas& canvas) {
  double lo = -1e9, hi = 1e9;
  const double lower[2] = {0, 0}, upper[2] = {static_cast<double>(canvas.width), static_cast<double>(canvas.height)};
  for (int k = 0; k < 2; ++k) {
    const double p = l.point[k], d = l.direction[k];
    if (std::abs(d) < 1e-12) {
      if (p < lower[k] || p > upper[k]) return std::nullopt;
      continue;
    }
    const double a = (lower[k] - p) / d, b = (upper[k] - p) / d;
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
  }
  if (lo > hi) return std::nullopt;
  return std::array<Eigen::Vector2d, 2>{l.point + lo * l.direction, l.point + hi * l.direction};
}

void add_projected(const std::vector<Eigen::Vector3d>& points, const core::Camera& camera, std::uint8_t label,
                   protocol::Overlay& ov) {
  protocol::Overlay::Curve c{label, {}};
  for (const Eigen::Vector3d& p : points) {
    try {
      c.points.push_back(px(camera.project(p).head<2>()));
    } catch (const std::exception&) {
      // Behind a perspective eye: the curve is cut there.
    }
  }
  ov.curves.push_back(std::move(c));
}

void add_epipolar_lines(const std::vector<Eigen::Vector3d>& world, const core::Camera& drawn_in,
                        const core::Camera& camera, protocol::Overlay& ov) {
  try {
    for (const core::EpipolarLine& l : core::epipolar_lines(world, drawn_in, camera))
      if (const auto seg = clipped(l, camera.view.canvas))
        ov.curves.push_back({overlay_label::epipolar_line, {px((*seg)[0]), px((*seg)[1])}});
  } catch (const std::exception&) {
    // The view looks along a sight line: the lines are points, none is drawn.
  }
}

void add_section_square(const std::vector<Eigen::Vector3d>& world, std::size_t i, const core::Camera& camera,
                        protocol::Overlay& ov) {
  const core::BishopFrame f = core::bishop_frames(world)[i];
  const double h = kSectionSquareHalf;
  std::vector<Eigen::Vector3d> square;
  for (const auto& [s, t] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}})
    square.push_back(world[i] + h * (s * f.b1 + t * f.b2));
  add_projected(square, camera, overlay_label::section_plane, ov);
}

}  // namespace

// seed §5.1.1-5.1.2.
protocol::Overlay curve_overlay(const core::Scene& scene, core::PartId id, const core::Camera& camera,
                                const std::optional<CurvePoint>& section_at,
                                const std::vector<Eigen::Vector3d>* moved) {
  protocol::Overlay ov;
  if (id == core::kNoPart || !scene.contains(id) || !scene.part(id).curve()) return ov;
  const std::vector<Eigen::Vector3d> world = core::world_curve(scene, id);
  const core::Camera& drawn_in = scene.part(id).curve()->drawn_in;
  if (degrees_between(drawn_in, camera) >= kLinesMinDegrees) add_epipolar_lines(world, drawn_in, camera, ov);
  add_projected(moved ? *moved : world, camera, overlay_label::curve, ov);
  if (section_at && section_at->part == id && section_at->point >= 0 &&
      static_cast<std::size_t>(section_at->point) < world.size())
    add_section_square(world, static_cast<std::size_t>(section_at->point), camera, ov);
  return ov;
}

}  // namespace inkshape::host
