#include "inkshape/core/io/scene_export.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <sstream>

#include <tiny_gltf.h>

#include "inkshape/core/sketch/errors.h"

#include "openmesh_export.h"

namespace inkshape::core {

MeshFormat mesh_format_for(const std::string& path) {
  const auto dot = path.rfind('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == "obj") return MeshFormat::obj;
  if (ext == "ply") return MeshFormat::ply;
  if (ext == "stl") return MeshFormat::stl;
  if (ext == "glb") return MeshFormat::glb;
  throw InvalidInput("unknown mesh format \"" + path + "\" (use .obj, .ply, .stl or .glb)");
}

std::string export_name(const Part& p) {
  std::string s = "part" + std::to_string(p.id) + (p.name.empty() ? "" : "_" + p.name);
  for (char& c : s)
    if (std::isspace(static_cast<unsigned char>(c)) || c == '(' || c == ')') c = '_';
  return s;
}

namespace {

std::string write_obj(const Scene& scene) {
  std::string out = "# inkshape scene: " + std::to_string(scene.size()) + " parts, world units (y up, eye on +z)\n";
  std::size_t base = 1;
  char buf[128];
  for (PartId id : scene.ids()) {
    const Mesh m = scene.world_mesh(id);
    out += "o " + export_name(scene.part(id)) + "\ng " + export_name(scene.part(id)) + "\n";
    for (const Eigen::Vector3d& p : m.positions) {
      std::snprintf(buf, sizeof buf, "v %.7g %.7g %.7g\n", p.x(), p.y(), p.z());
      out += buf;
    }
    for (const Eigen::Vector3d& n : m.normals) {
      std::snprintf(buf, sizeof buf, "vn %.6g %.6g %.6g\n", n.x(), n.y(), n.z());
      out += buf;
    }
    for (const auto& t : m.triangles) {
      const std::size_t a = t[0] + base, b = t[1] + base, c = t[2] + base;
      std::snprintf(buf, sizeof buf, "f %zu//%zu %zu//%zu %zu//%zu\n", a, a, b, b, c, c);
      out += buf;
    }
    base += m.positions.size();
  }
  return out;
}

// One glTF buffer view + accessor over float32 VEC3 data or uint32 indices.
template <typename T>
int add_accessor(tinygltf::Model& model, const std::vector<T>& data, int component, int type, int target,
                 std::size_t count, const std::vector<double>& min = {}, const std::vector<double>& max = {}) {
  tinygltf::Buffer& buffer = model.buffers[0];
  while (buffer.data.size() % 4) buffer.data.push_back(0);
  const std::size_t offset = buffer.data.size();
  const std::size_t bytes = data.size() * sizeof(T);
  buffer.data.resize(offset + bytes);
  std::memcpy(buffer.data.data() + offset, data.data(), bytes);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = bytes;
  view.target = target;
  model.bufferViews.push_back(view);
  tinygltf::Accessor acc;
  acc.bufferView = static_cast<int>(model.bufferViews.size() - 1);
  acc.componentType = component;
  acc.type = type;
  acc.count = count;
  acc.minValues = min;
  acc.maxValues = max;
  model.accessors.push_back(acc);
  return static_cast<int>(model.accessors.size() - 1);
}

std::string write_glb(const Scene& scene) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "inkshape";
  model.buffers.emplace_back();
  model.materials.emplace_back();
  model.materials[0].name = "clay";
  model.materials[0].pbrMetallicRoughness.baseColorFactor = {0.85, 0.78, 0.70, 1.0};
  model.materials[0].pbrMetallicRoughness.metallicFactor = 0.0;
  model.materials[0].pbrMetallicRoughness.roughnessFactor = 0.8;
  std::map<PartId, int> node_of;
  for (PartId id : scene.ids()) {
    const Part& p = scene.part(id);
    std::vector<float> pos, nrm;
    std::vector<double> lo(3, 1e300), hi(3, -1e300);
    for (const Eigen::Vector3d& v : p.mesh().positions)
      for (int k = 0; k < 3; ++k) {
        pos.push_back(static_cast<float>(v[k]));
        lo[static_cast<std::size_t>(k)] =
            std::min(lo[static_cast<std::size_t>(k)], static_cast<double>(static_cast<float>(v[k])));
        hi[static_cast<std::size_t>(k)] =
            std::max(hi[static_cast<std::size_t>(k)], static_cast<double>(static_cast<float>(v[k])));
      }
    for (const Eigen::Vector3d& v : p.mesh().normals)
      for (int k = 0; k < 3; ++k) nrm.push_back(static_cast<float>(v[k]));
    std::vector<std::uint32_t> idx;
    for (const auto& t : p.mesh().triangles) idx.insert(idx.end(), t.begin(), t.end());
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = 0;
    prim.attributes["POSITION"] = add_accessor(model, pos, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                               TINYGLTF_TARGET_ARRAY_BUFFER, p.mesh().positions.size(), lo, hi);
    prim.attributes["NORMAL"] = add_accessor(model, nrm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                             TINYGLTF_TARGET_ARRAY_BUFFER, p.mesh().normals.size());
    prim.indices = add_accessor(model, idx, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, idx.size());
    tinygltf::Mesh mesh;
    mesh.name = export_name(p);
    mesh.primitives.push_back(prim);
    model.meshes.push_back(mesh);
    tinygltf::Node node;
    node.name = export_name(p);
    node.mesh = static_cast<int>(model.meshes.size() - 1);
    const Eigen::Matrix4d m = p.local.matrix();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) node.matrix.push_back(m(r, c));  // column-major
    model.nodes.push_back(node);
    node_of[id] = static_cast<int>(model.nodes.size() - 1);
  }
  tinygltf::Scene s;
  for (PartId id : scene.ids()) {
    const Part& p = scene.part(id);
    if (p.parent == kNoPart) s.nodes.push_back(node_of[id]);
    for (PartId c : p.children) model.nodes[static_cast<std::size_t>(node_of[id])].children.push_back(node_of[c]);
  }
  model.scenes.push_back(s);
  model.defaultScene = 0;
  std::ostringstream out(std::ios::binary);
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true))
    throw ExportFailure("tinygltf could not write the scene");
  return out.str();
}

}  // namespace

std::string export_scene(const Scene& scene, MeshFormat format) {
  if (scene.size() == 0) throw InvalidOperation("the scene is empty: nothing to export");
  switch (format) {
    case MeshFormat::obj: return write_obj(scene);
    case MeshFormat::glb: return write_glb(scene);
    case MeshFormat::ply:
    case MeshFormat::stl: {
      std::vector<Mesh> meshes;
      for (PartId id : scene.ids()) meshes.push_back(scene.world_mesh(id));
      return detail::write_with_openmesh(meshes, format == MeshFormat::ply ? ".ply" : ".stl");
    }
  }
  throw InvalidInput("unknown mesh format");
}

}  // namespace inkshape::core
