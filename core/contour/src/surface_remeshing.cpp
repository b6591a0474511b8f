#include "inkshape/core/contour/surface_remeshing.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>
#include <cmath>
#include <optional>
#include <set>
#include <vector>

#include "inkshape/core/contour/self_intersections.h"

namespace inkshape::core {

namespace {

// The only file that sees CGAL's remesher (docs/architecture.md, "Dependencies").
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;

Mesh to_mesh(const SurfaceMesh& m) {
  Mesh out;
  std::vector<std::uint32_t> index(m.number_of_vertices() + m.number_of_removed_vertices(), 0);
  for (auto v : m.vertices()) {
    index[v.idx()] = static_cast<std::uint32_t>(out.positions.size());
    const auto& p = m.point(v);
    out.positions.emplace_back(p.x(), p.y(), p.z());
  }
  for (auto f : m.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) t[static_cast<std::size_t>(k++)] = index[v.idx()];
    out.triangles.push_back(t);
  }
  compute_vertex_normals(out);
  return out;
}

/// The mesh as CGAL's, its protected edges marked, and their mean length; nullopt when it is not a
/// closed oriented surface CGAL can hold.
struct Prepared {
  SurfaceMesh m;
  SurfaceMesh::Property_map<SurfaceMesh::Edge_index, bool> constrained;
  double mean_protected = 0;
};
std::optional<Prepared> prepared(const Mesh& mesh, const std::vector<std::pair<int, int>>& protected_edges) {
  Prepared p;
  std::vector<SurfaceMesh::Vertex_index> v;
  for (const Eigen::Vector3d& q : mesh.positions) v.push_back(p.m.add_vertex(K::Point_3(q.x(), q.y(), q.z())));
  for (const auto& t : mesh.triangles)
    if (p.m.add_face(v[t[0]], v[t[1]], v[t[2]]) == SurfaceMesh::null_face()) return std::nullopt;
  p.constrained = p.m.add_property_map<SurfaceMesh::Edge_index, bool>("e:protected", false).first;
  double length = 0;
  std::size_t count = 0;
  for (const auto& [a, b] : protected_edges) {
    const auto h = p.m.halfedge(v[static_cast<std::size_t>(a)], v[static_cast<std::size_t>(b)]);
    if (h == SurfaceMesh::null_halfedge()) continue;
    p.constrained[p.m.edge(h)] = true;
    length += (mesh.positions[static_cast<std::size_t>(a)] - mesh.positions[static_cast<std::size_t>(b)]).norm();
    ++count;
  }
  p.mean_protected = count > 0 ? length / static_cast<double>(count) : 0.0;
  return p;
}

/// CGAL's isotropic remeshing at `target` with the protected edges kept. Its precondition: none of
/// them longer than 4/3 of the target (the remesher may neither split nor collapse them); a longer
/// one, a fold that dives in depth beside a cusp, is split first, on itself, and stays protected.
Mesh remeshed(Prepared& p, double target, int iterations) {
  namespace pmp = CGAL::Polygon_mesh_processing;
  std::vector<SurfaceMesh::Edge_index> long_edges;
  for (auto e : p.m.edges())
    if (p.constrained[e] &&
        std::sqrt(CGAL::squared_distance(p.m.point(p.m.vertex(e, 0)), p.m.point(p.m.vertex(e, 1)))) > 4.0 / 3.0 * target)
      long_edges.push_back(e);
  if (!long_edges.empty())
    pmp::split_long_edges(long_edges, target, p.m, pmp::parameters::edge_is_constrained_map(p.constrained));
  pmp::isotropic_remeshing(faces(p.m), target, p.m,
                           pmp::parameters::number_of_iterations(iterations)
                               .edge_is_constrained_map(p.constrained)
                               .protect_constraints(true));
  p.m.collect_garbage();
  return to_mesh(p.m);
}

}  // namespace

// seed §3.7.1.
SurfaceRemeshing remesh_surface(const Mesh& mesh, const std::vector<std::pair<int, int>>& protected_edges,
                                const SurfaceRemeshingOptions& o) {
  std::optional<Prepared> p = prepared(mesh, protected_edges);
  if (!p) return {mesh, false, 0};
  const double target = o.target_edge > 0 ? o.target_edge : p->mean_protected;
  if (target <= 0) return {mesh, false, 0};
  // Where the sheets fold tightly (beside a cusp) the remesher's projection may carry a vertex onto
  // the neighbouring sheet; fewer iterations move less. The first result that does not intersect
  // itself is kept, else the surface as it was.
  std::size_t crossings = 0;
  for (const int iterations : {o.iterations, 1}) {
    if (iterations != o.iterations) p = prepared(mesh, protected_edges);
    SurfaceRemeshing out{remeshed(*p, target, iterations), true, 0};
    out.self_intersections = count_self_intersections(out.mesh);
    if (out.self_intersections == 0) return out;
    crossings = out.self_intersections;
    if (iterations <= 1) break;
  }
  return {mesh, false, crossings};
}

}  // namespace inkshape::core
