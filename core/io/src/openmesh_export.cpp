#include "openmesh_export.h"

#include <sstream>
#include <stdexcept>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core::detail {

namespace {
struct Traits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3f;
  using Normal = OpenMesh::Vec3f;
  VertexAttributes(OpenMesh::Attributes::Normal);
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;
}  // namespace

std::string write_with_openmesh(const std::vector<Mesh>& meshes, const std::string& extension) {
  TriMesh om;
  for (const Mesh& m : meshes) {
    std::vector<TriMesh::VertexHandle> handles;
    handles.reserve(m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      const Eigen::Vector3d& p = m.positions[i];
      auto v = om.add_vertex(
          TriMesh::Point(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
      if (i < m.normals.size()) {
        const Eigen::Vector3d& n = m.normals[i];
        om.set_normal(v,
                      TriMesh::Normal(static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())));
      }
      handles.push_back(v);
    }
    for (const auto& t : m.triangles) {
      // add_face refuses non-manifold configurations; our meshes are manifold, so a refusal is a bug.
      if (!om.add_face(handles[t[0]], handles[t[1]], handles[t[2]]).is_valid())
        throw NumericalFailure("mesh export: a triangle would make the mesh non-manifold");
    }
  }
  OpenMesh::IO::Options opt = OpenMesh::IO::Options::Binary;
  if (extension == ".ply") opt += OpenMesh::IO::Options::VertexNormal;
  std::ostringstream out(std::ios::binary);
  omlog().disable();  // OpenMesh's STL writer logs "write binary file" to stderr on every call
  if (!OpenMesh::IO::write_mesh(om, out, extension, opt)) throw ExportFailure("OpenMesh could not write " + extension);
  return out.str();
}

}  // namespace inkshape::core::detail
