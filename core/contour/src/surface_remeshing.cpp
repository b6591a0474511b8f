#include "inkshape/core/contour/surface_remeshing.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>
#include <set>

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

}  // namespace

// seed §3.7.1.
SurfaceRemeshing remesh_surface(const Mesh& mesh, const std::vector<std::pair<int, int>>& protected_edges,
                                const SurfaceRemeshingOptions& o) {
  SurfaceMesh m;
  std::vector<SurfaceMesh::Vertex_index> v;
  for (const Eigen::Vector3d& p : mesh.positions) v.push_back(m.add_vertex(K::Point_3(p.x(), p.y(), p.z())));
  for (const auto& t : mesh.triangles)
    if (m.add_face(v[t[0]], v[t[1]], v[t[2]]) == SurfaceMesh::null_face()) return {mesh, false, 0};
  auto constrained = m.add_property_map<SurfaceMesh::Edge_index, bool>("e:protected", false).first;
  double length = 0;
  std::size_t count = 0;
  for (const auto& [a, b] : protected_edges) {
    const auto h = m.halfedge(v[static_cast<std::size_t>(a)], v[static_cast<std::size_t>(b)]);
    if (h == SurfaceMesh::null_halfedge()) continue;
    constrained[m.edge(h)] = true;
    length += (mesh.positions[static_cast<std::size_t>(a)] - mesh.positions[static_cast<std::size_t>(b)]).norm();
    ++count;
  }
  const double target = o.target_edge > 0 ? o.target_edge : (count > 0 ? length / static_cast<double>(count) : 0.0);
  if (target <= 0) return {mesh, false, 0};
  namespace pmp = CGAL::Polygon_mesh_processing;
  pmp::isotropic_remeshing(faces(m), target, m,
                           pmp::parameters::number_of_iterations(o.iterations)
                               .edge_is_constrained_map(constrained)
                               .protect_constraints(true));
  m.collect_garbage();
  SurfaceRemeshing out{to_mesh(m), true, 0};
  out.self_intersections = count_self_intersections(out.mesh);
  if (out.self_intersections > 0) return {mesh, false, out.self_intersections};
  return out;
}

}  // namespace inkshape::core
