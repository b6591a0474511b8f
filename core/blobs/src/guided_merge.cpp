#include "inkshape/core/blobs/guided_merge.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "inkshape/core/geometry/contour_generator.h"
#include "inkshape/core/implicit/polygonizer.h"
#include "inkshape/core/sketch/errors.h"

#include "stroke_projection.h"

namespace inkshape::core {

namespace {

/// The neck: the projected profile revolved about the axis through the parts' centres, as a
/// field (distance to the axis minus the profile's radius there), scaled like the blobs' fields
/// (1 per plus_offset); large outside the profile's extent along the axis.
class Neck {
 public:
  /// Throws InvalidOperation when the centres coincide or the profile does not run between them.
  Neck(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& ca, const Eigen::Vector3d& cb, double scale)
      : ca_(ca), scale_(scale) {
    if ((cb - ca).norm() < 1e-9) throw InvalidOperation("the two parts share their centre: no axis to merge along");
    axis_ = (cb - ca).normalized();
    for (const Eigen::Vector3d& p : points) {
      const double t = (p - ca).dot(axis_);
      profile_.emplace_back(t, (p - (ca + t * axis_)).norm());
    }
    std::sort(profile_.begin(), profile_.end());
    if (profile_.back().first - profile_.front().first < 1e-6)
      throw InvalidOperation("the guidance stroke does not run between the parts");
  }
  double value(const Eigen::Vector3d& x) const {
    const double t = (x - ca_).dot(axis_);
    if (t < profile_.front().first || t > profile_.back().first) return 1e6;
    return scale_ * ((x - (ca_ + t * axis_)).norm() - radius_at(t));
  }
  double max_radius() const {
    return std::max_element(profile_.begin(), profile_.end(), [](auto& a, auto& b) { return a.second < b.second; })
        ->second;
  }

 private:
  double radius_at(double t) const {
    auto it = std::lower_bound(profile_.begin(), profile_.end(), std::make_pair(t, -1e300));
    if (it == profile_.begin()) return it->second;
    if (it == profile_.end()) return profile_.back().second;
    const auto& [t1, r1] = *it;
    const auto& [t0, r0] = *(it - 1);
    return t1 - t0 < 1e-12 ? r1 : r0 + (r1 - r0) * (t - t0) / (t1 - t0);
  }

  Eigen::Vector3d ca_, axis_;
  double scale_;
  std::vector<std::pair<double, double>> profile_;  // (t along the axis, radius)
};

/// The union of the two blobs and the neck, polygonized at `cell` from seeds on both surfaces
/// and the profile, within bounds around both meshes.
Mesh polygonize_union(const GuidedMergeInput& in, const std::function<double(const Eigen::Vector3d&)>& union_value,
                      const std::vector<Eigen::Vector3d>& profile, double cell) {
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
  for (const Blob* b : {&in.first, &in.second})
    for (const Constraint& c : b->surface.constraints())
      if (c.value == 0.0) seeds.push_back(c.position);
  seeds.insert(seeds.end(), profile.begin(), profile.end());
  PolygonizeOptions po;
  po.cell_size = cell;
  const auto [lo_a, hi_a] = in.first.mesh.bounds();
  const auto [lo_b, hi_b] = in.second.mesh.bounds();
  const Eigen::Vector3d lo = lo_a.cwiseMin(lo_b), hi = hi_a.cwiseMax(hi_b);
  po.bounds_min = lo - Eigen::Vector3d::Constant((hi - lo).maxCoeff());
  po.bounds_max = hi + Eigen::Vector3d::Constant((hi - lo).maxCoeff());
  return polygonize(field, seeds, po).mesh;
}

/// The drawn profile's zero points, at least `spacing` apart (its ends always), each with a plus
/// point along its in-plane normal turned out of the union. Always kept by the fit (pairs -1).
void add_profile_constraints(const detail::ProjectedStroke& path, double spacing, double plus_offset,
                             const std::function<double(const Eigen::Vector3d&)>& union_value,
                             std::vector<Constraint>& candidates, std::vector<int>& pairs) {
  std::size_t last = 0;
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    if (i != 0 && i + 1 != path.points.size() && (path.points[i] - path.points[last]).norm() < spacing) continue;
    last = i;
    const Eigen::Vector3d& p = path.points[i];
    Eigen::Vector3d n = path.normals[i];
    if (union_value(p + 0.01 * n) < union_value(p - 0.01 * n)) n = -n;
    candidates.push_back({p, 0.0});
    candidates.push_back({p + plus_offset * n, 1.0});
    pairs.push_back(-1);
    pairs.push_back(-1);
  }
}

}  // namespace

// seed §4.3.3, "Merging with a guidance stroke (with local influence)".
MergedBlob merge_blobs_guided(const GuidedMergeInput& in, const Stroke& guide, const View& view,
                              const BlobOptions& blobs, const MergeOptions& o) {
  const VariationalImplicit& f = in.first.surface;
  const VariationalImplicit& g = in.second.surface;
  const double width = merged_width({in.first.width, in.second.width}, blobs, o);
  const detail::ProjectedStroke path = detail::project_between_silhouettes(
      guide, view, contour_generator(in.first.mesh, view), contour_generator(in.second.mesh, view), o.snap_px,
      blobs.inflation.resample_px);
  const Eigen::Vector3d s_pt = path.start, e_pt = path.end;
  const double s = g.value(s_pt), e = f.value(e_pt);
  const double cell = blob_cell_size(width, blobs);
  const double spacing = o.sample_spacing * cell;
  const double scale = 1.0 / o.plus_offset;
  const Neck neck(path.points, in.first_centre, in.second_centre, scale);
  auto union_value = [&](const Eigen::Vector3d& x) { return std::min({f.value(x), g.value(x), neck.value(x)}); };
  const Mesh joined = polygonize_union(in, union_value, path.points, cell);

  // Constraints: samples of the union, except (a) the seed's extrusion-space triangles near S and
  // E, (b) a band around each crease where two of the three surfaces meet (within a crease radius
  // of another surface), which the refit fills with a fillet; then the guidance profile itself.
  auto distance_to_ends = [&](const Eigen::Vector3d& v) { return std::min((v - s_pt).norm(), (v - e_pt).norm()); };
  auto in_triangle = [&](double value, double corner, double d) {
    return value >= 0 && d >= 0 && corner > 0 && value / corner + d / o.sigma <= 1.0;
  };
  const double crease = std::max(2.0 * spacing, 0.5 * neck.max_radius());
  auto keep = [&](const Eigen::Vector3d& v) {
    double vals[3] = {f.value(v), g.value(v), neck.value(v)};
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
  add_profile_constraints(path, spacing, o.plus_offset, union_value, candidates, pairs);
  return fit_merged_blob(candidates, pairs, width, blobs, o);
}

}  // namespace inkshape::core
