#include "inkshape/core/contour/self_intersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <iterator>
#include <vector>

namespace inkshape::core {

// The only file that sees CGAL's Polygon Mesh Processing (docs/architecture.md, "Dependencies").
std::size_t count_self_intersections(const Mesh& mesh) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
  SurfaceMesh m;
  std::vector<SurfaceMesh::Vertex_index> v;
  for (const Eigen::Vector3d& p : mesh.positions) v.push_back(m.add_vertex(K::Point_3(p.x(), p.y(), p.z())));
  std::size_t unadded = 0;
  for (const auto& t : mesh.triangles)
    if (m.add_face(v[t[0]], v[t[1]], v[t[2]]) == SurfaceMesh::null_face()) ++unadded;
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(m, std::back_inserter(pairs));
  return pairs.size() + unadded;
}

}  // namespace inkshape::core
