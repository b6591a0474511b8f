#include "inkshape/core/blobs/guided_merge.h"

#include <algorithm>
#include <cmath>

#include "inkshape/core/geometry/contour_generator.h"
#include "inkshape/core/implicit/polygonizer.h"
#include "inkshape/core/sketch/errors.h"
#include "stroke_projection.h"

namespace inkshape::core {

// seed §4.3.3, "Merging with a guidance stroke (with local influence)".
MergedBlob merge_blobs_guided(const GuidedMergeInput& in, const Stroke& guide, const View& view, const BlobOptions& blobs,
                              const MergeOptions& o) {
  const VariationalImplicit& f = in.first.surface;
  const VariationalImplicit& g = in.second.surface;
  const Mesh &mesh_f = in.first.mesh, &mesh_g = in.second.mesh;
  const double width = merged_width({in.first.width, in.second.width}, blobs, o);

  const detail::ProjectedStroke path = detail::project_between_silhouettes(
      guide, view, contour_generator(mesh_f, view), contour_generator(mesh_g, view), o.snap_px, blobs.inflation.resample_px);
  const Eigen::Vector3d s_pt = path.start, e_pt = path.end;
  const double s = g.value(s_pt), e = f.value(e_pt);
  const double cell = blob_cell_size(width, blobs);
  const double spacing = o.sample_spacing * cell;

  // The neck: the projected profile revolved about the axis through the parts' centres, as a
  // field (distance to the axis minus the profile's radius there), scaled like the blobs' fields
  // (1 per plus_offset).
  const Eigen::Vector3d ca = in.first_centre;
  const Eigen::Vector3d cb = in.second_centre;
  if ((cb - ca).norm() < 1e-9) throw InvalidOperation("the two parts share their centre: no axis to merge along");
  const Eigen::Vector3d axis = (cb - ca).normalized();
  std::vector<std::pair<double, double>> profile;  // (t along the axis, radius)
  for (const Eigen::Vector3d& p : path.points) {
    const double t = (p - ca).dot(axis);
    profile.emplace_back(t, (p - (ca + t * axis)).norm());
  }
  std::sort(profile.begin(), profile.end());
  if (profile.back().first - profile.front().first < 1e-6) throw InvalidOperation("the guidance stroke does not run between the parts");
  auto radius_at = [&](double t) {
    auto it = std::lower_bound(profile.begin(), profile.end(), std::make_pair(t, -1e300));
    if (it == profile.begin()) return it->second;
    if (it == profile.end()) return profile.back().second;
    const auto& [t1, r1] = *it;
    const auto& [t0, r0] = *(it - 1);
    return t1 - t0 < 1e-12 ? r1 : r0 + (r1 - r0) * (t - t0) / (t1 - t0);
  };
  const double scale = 1.0 / o.plus_offset;
  auto tube = [&](const Eigen::Vector3d& x) {
    const double t = (x - ca).dot(axis);
    if (t < profile.front().first || t > profile.back().first) return 1e6;
    return scale * ((x - (ca + t * axis)).norm() - radius_at(t));
  };
  // The union of the two blobs and the neck, polygonized, is what gets sampled.
  auto union_value = [&](const Eigen::Vector3d& x) { return std::min({f.value(x), g.value(x), tube(x)}); };
  ScalarField field{union_value, [&](const Eigen::Vector3d& x, Eigen::Vector3d& grad) {
                      const double h = 1e-5;
                      for (int k = 0; k < 3; ++k) {
                        Eigen::Vector3d d = Eigen::Vector3d::Zero();
                        d[k] = h;
                        grad[k] = (union_value(x + d) - union_value(x - d)) / (2 * h);
                      }
                      return union_value(x);
                    }};
  std::vector<Eigen::Vector3d> seeds;
  for (const Constraint& c : f.constraints()) if (c.value == 0.0) seeds.push_back(c.position);
  for (const Constraint& c : g.constraints()) if (c.value == 0.0) seeds.push_back(c.position);
  seeds.insert(seeds.end(), path.points.begin(), path.points.end());
  PolygonizeOptions po;
  po.cell_size = cell;
  const auto [lo_a, hi_a] = mesh_f.bounds();
  const auto [lo_b, hi_b] = mesh_g.bounds();
  const Eigen::Vector3d lo = lo_a.cwiseMin(lo_b), hi = hi_a.cwiseMax(hi_b);
  po.bounds_min = lo - Eigen::Vector3d::Constant((hi - lo).maxCoeff());
  po.bounds_max = hi + Eigen::Vector3d::Constant((hi - lo).maxCoeff());
  const Mesh joined = polygonize(field, seeds, po).mesh;

  // Constraints: samples of the union, except (a) the seed's extrusion-space triangles near S and
  // E, (b) a band around each crease where two of the three surfaces meet (within a crease radius
  // of another surface), which the refit fills with a fillet; then the guidance profile itself.
  auto distance_to_ends = [&](const Eigen::Vector3d& v) { return std::min((v - s_pt).norm(), (v - e_pt).norm()); };
  auto in_triangle = [&](double value, double corner, double d) {
    return value >= 0 && d >= 0 && corner > 0 && value / corner + d / o.sigma <= 1.0;
  };
  const double crease = std::max(2.0 * spacing, 0.5 * std::max_element(profile.begin(), profile.end(),
                                                                         [](auto& a, auto& b) { return a.second < b.second; })->second);
  auto keep = [&](const Eigen::Vector3d& v) {
    double vals[3] = {f.value(v), g.value(v), tube(v)};
    std::sort(vals, vals + 3);
    if (vals[1] < crease * scale) return false;  // near a crease
    const double fv = f.value(v), gv = g.value(v);
    if (std::abs(fv) <= std::abs(gv) && in_triangle(gv, s, distance_to_ends(v))) return false;  // first blob's vertex
    if (std::abs(gv) < std::abs(fv) && in_triangle(fv, e, distance_to_ends(v))) return false;   // second blob's vertex
    return fv >= o.delta - 1e-12 || gv >= o.delta - 1e-12;
  };
  std::vector<Constraint> candidates;
  std::vector<int> pairs;
  sample_surface_constraints(joined, spacing, o.plus_offset, keep, candidates, pairs);
  std::size_t last = 0;
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    if (i != 0 && i + 1 != path.points.size() && (path.points[i] - path.points[last]).norm() < spacing) continue;
    last = i;
    const Eigen::Vector3d& p = path.points[i];
    Eigen::Vector3d n = path.normals[i];
    if (union_value(p + 0.01 * n) < union_value(p - 0.01 * n)) n = -n;
    candidates.push_back({p, 0.0});
    candidates.push_back({p + o.plus_offset * n, 1.0});
    pairs.push_back(-1);  // the drawn profile is always kept
    pairs.push_back(-1);
  }
  return fit_merged_blob(candidates, pairs, width, blobs, o);
}

}  // namespace inkshape::core
