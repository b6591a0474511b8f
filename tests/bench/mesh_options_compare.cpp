// The display-mesh options of docs/implicit_surfaces.md §4 side by side on the circle and the
// animal: the seed's polygonization, CGAL's isotropic remeshing (uniform target, projected onto
// the implicit by a functor), and inkshape's curvature-sized remeshing with one or two iterations
// and without chord compensation. Per option: triangles, the share with an angle under 5°, 10°
// and 20°, the worst vertex distance to the zero set and the silhouette IoU with the drawing,
// and the time from fitted surface to mesh.
//   cmake --build build --target mesh_options_compare && build/tests/bench/mesh_options_compare
// Not built by default (CGAL's remesher is a heavy header).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>

#include "inkshape/core/blobs/blob.h"
#include "inkshape/core/geometry/silhouette.h"
#include "inkshape/core/io/sketch_json.h"

#include "mesh_angles.h"
#include "stroke_fill.h"

namespace {

using namespace inkshape::core;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
using Clock = std::chrono::steady_clock;
using test_fixtures::fill_stroke;

Sketch load(const std::string& name) {
  std::ifstream in(std::string(INKSHAPE_SKETCHES) + "/" + name + ".json");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_sketch_json(ss.str());
}

Eigen::Vector3d onto(const VariationalImplicit& f, Eigen::Vector3d x) {
  for (int i = 0; i < 6; ++i) {
    Eigen::Vector3d g;
    const double v = f.value_and_gradient(x, g);
    if (g.squaredNorm() < 1e-24) break;
    x -= v * g / g.squaredNorm();
  }
  return x;
}

/// CGAL's isotropic remeshing of the seed's polygonization at a uniform target, every created or
/// moved vertex projected onto the implicit.
Mesh cgal_remesh(const Mesh& mesh, const VariationalImplicit& f, double target) {
  SurfaceMesh m;
  std::vector<SurfaceMesh::Vertex_index> v;
  for (const auto& p : mesh.positions) v.push_back(m.add_vertex(K::Point_3(p.x(), p.y(), p.z())));
  for (const auto& t : mesh.triangles) m.add_face(v[t[0]], v[t[1]], v[t[2]]);
  auto project = [&](SurfaceMesh::Vertex_index vi) {
    const auto& p = m.point(vi);
    const Eigen::Vector3d q = onto(f, {p.x(), p.y(), p.z()});
    return K::Point_3(q.x(), q.y(), q.z());
  };
  namespace pmp = CGAL::Polygon_mesh_processing;
  pmp::isotropic_remeshing(faces(m), target, m, pmp::parameters::number_of_iterations(3).projection_functor(project));
  m.collect_garbage();
  Mesh out;
  for (auto vi : m.vertices()) {
    const auto& p = m.point(vi);
    out.positions.emplace_back(p.x(), p.y(), p.z());
  }
  for (auto fi : m.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (auto vi : CGAL::vertices_around_face(m.halfedge(fi), m)) t[static_cast<std::size_t>(k++)] = vi.idx();
    out.triangles.push_back(t);
  }
  return out;
}

struct Row {
  std::size_t triangles = 0;
  double under5 = 0, under10 = 0, under20 = 0, distance_px = 0, iou = 0, ms = 0;
};

void add(Row& r, const Mesh& m, const Blob& b, const Stroke& s, const View& view, const Canvas& canvas, double ms) {
  const double n = static_cast<double>(m.triangles.size());
  auto weigh = [&](double share) { return share * n; };
  r.under5 += weigh(inkshape::core::test_fixtures::share_with_angle_under(m, 5));
  r.under10 += weigh(inkshape::core::test_fixtures::share_with_angle_under(m, 10));
  r.under20 += weigh(inkshape::core::test_fixtures::share_with_angle_under(m, 20));
  r.triangles += m.triangles.size();
  for (const auto& p : m.positions) {
    Eigen::Vector3d g;
    r.distance_px =
        std::max(r.distance_px, std::abs(b.surface.value_and_gradient(p, g)) / g.norm() * view.pixels_per_unit());
  }
  r.iou = r.iou == 0 ? 1.0 : r.iou;
  r.iou = std::min(r.iou, intersection_over_union(rasterize_silhouette(m, view), fill_stroke(s, canvas)));
  r.ms += ms;
}

void compare(const std::string& name) {
  const Sketch sk = load(name);
  const View view{sk.canvas};
  const char* labels[] = {"seed polygonization",   "CGAL isotropic, L = w/6", "CGAL isotropic, L = w/8",
                          "inkshape, 1 iteration", "inkshape, 2 iterations",  "inkshape, no compensation"};
  Row rows[6];
  for (const Stroke& s : sk.strokes) {
    BlobOptions seed;
    seed.mesh.remesh = false;
    auto t0 = Clock::now();
    const Blob b = inflate_stroke(s, view, seed);
    const double fit_ms = b.fit_ms;
    add(rows[0], b.mesh, b, s, view, sk.canvas,
        std::chrono::duration<double, std::milli>(Clock::now() - t0).count() - fit_ms);
    for (int k = 0; k < 2; ++k) {
      t0 = Clock::now();
      const Mesh m = cgal_remesh(b.mesh, b.surface, b.width / (k == 0 ? 6.0 : 8.0));
      add(rows[1 + k], m, b, s, view, sk.canvas,
          b.polygonize_ms + std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    for (int k = 0; k < 3; ++k) {
      BlobOptions o;
      if (k == 1) o.mesh.iterations = 2;
      if (k == 2) o.mesh.max_offset_px = 0;
      t0 = Clock::now();
      const Blob r = polygonize_blob(b.surface, b.width, o);
      add(rows[3 + k], r.mesh, b, s, view, sk.canvas,
          std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
  }
  std::printf(
      "\n%s (%zu strokes)\n| option | triangles | < 5° | < 10° | < 20° | worst distance px | IoU | ms "
      "|\n|---|---|---|---|---|---|---|---|\n",
      name.c_str(), sk.strokes.size());
  for (int i = 0; i < 6; ++i) {
    const double n = static_cast<double>(rows[i].triangles);
    std::printf("| %s | %zu | %.2f %% | %.2f %% | %.2f %% | %.3f | %.4f | %.1f |\n", labels[i], rows[i].triangles,
                100 * rows[i].under5 / n, 100 * rows[i].under10 / n, 100 * rows[i].under20 / n, rows[i].distance_px,
                rows[i].iou, rows[i].ms);
  }
}

}  // namespace

int main() {
  compare("circle");
  compare("animal_blobs");
}
