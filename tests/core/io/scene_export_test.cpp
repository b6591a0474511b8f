#include "inkshape/core/io/scene_export.h"

#include <cstring>
#include <sstream>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

class SceneExport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { session_ = new Session(session_of("animal_blobs")); }
  static void TearDownTestSuite() { delete session_; }
  static const Scene& scene() { return session_->scene(); }
  static std::size_t total(auto member) {
    std::size_t n = 0;
    for (PartId id : scene().ids()) n += (scene().part(id).mesh().*member).size();
    return n;
  }
  static Session* session_;
};
Session* SceneExport::session_ = nullptr;

TEST_F(SceneExport, ObjHasAGroupPerPartAndValidIndices) {
  const std::string obj = export_scene(scene(), MeshFormat::obj);
  std::istringstream in(obj);
  std::string line;
  std::size_t groups = 0, v = 0, vn = 0, f = 0, bad = 0;
  while (std::getline(in, line)) {
    if (line.rfind("g ", 0) == 0)
      ++groups;
    else if (line.rfind("v ", 0) == 0)
      ++v;
    else if (line.rfind("vn ", 0) == 0)
      ++vn;
    else if (line.rfind("f ", 0) == 0) {
      ++f;
      std::size_t a, b, c, a2, b2, c2;
      if (std::sscanf(line.c_str(), "f %zu//%zu %zu//%zu %zu//%zu", &a, &a2, &b, &b2, &c, &c2) != 6 || a > v || b > v ||
          c > v || a == 0)
        ++bad;
    }
  }
  EXPECT_EQ(groups, 7u);
  EXPECT_EQ(v, total(&Mesh::positions));
  EXPECT_EQ(vn, v);
  EXPECT_EQ(f, total(&Mesh::triangles));
  EXPECT_EQ(bad, 0u);
}

TEST_F(SceneExport, BinaryStlHasEveryTriangle) {
  const std::string stl = export_scene(scene(), MeshFormat::stl);
  ASSERT_GE(stl.size(), 84u);
  std::uint32_t n = 0;
  std::memcpy(&n, stl.data() + 80, 4);
  EXPECT_EQ(n, total(&Mesh::triangles));
  EXPECT_EQ(stl.size(), 84u + 50u * n);
}

TEST_F(SceneExport, PlyHeaderCountsVerticesAndFaces) {
  const std::string ply = export_scene(scene(), MeshFormat::ply);
  const std::string header = ply.substr(0, ply.find("end_header"));
  EXPECT_NE(header.find("format binary_little_endian"), std::string::npos) << header;
  EXPECT_NE(header.find("element vertex " + std::to_string(total(&Mesh::positions))), std::string::npos) << header;
  EXPECT_NE(header.find("element face " + std::to_string(total(&Mesh::triangles))), std::string::npos) << header;
}

// The glb holds the hierarchy as nodes, and node transform x mesh = the world mesh, which lies over
// the drawing seen from +z (x_w = (x_px - W/2) * 6 / W).
TEST_F(SceneExport, GlbNodesCarryTheHierarchyInWorldUnits) {
  const std::string glb = export_scene(scene(), MeshFormat::glb);
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(glb.data()),
                                          static_cast<unsigned>(glb.size())))
      << err;
  ASSERT_EQ(model.nodes.size(), 7u);
  ASSERT_EQ(model.scenes.size(), 1u);
  ASSERT_EQ(model.scenes[0].nodes.size(), 1u);  // the body is the only root
  const tinygltf::Node& body = model.nodes[static_cast<std::size_t>(model.scenes[0].nodes[0])];
  EXPECT_EQ(body.children.size(), 6u);
  // Body: its x extent in world units is the drawn 240..760 px.
  Eigen::Matrix4d m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m(r, c) = body.matrix[static_cast<std::size_t>(c * 4 + r)];
  const tinygltf::Accessor& acc = model.accessors[static_cast<std::size_t>(
      model.meshes[static_cast<std::size_t>(body.mesh)].primitives[0].attributes.at("POSITION"))];
  const tinygltf::BufferView& bv = model.bufferViews[static_cast<std::size_t>(acc.bufferView)];
  const float* p = reinterpret_cast<const float*>(model.buffers[0].data.data() + bv.byteOffset + acc.byteOffset);
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 0; i < acc.count; ++i) {
    const Eigen::Vector4d w = m * Eigen::Vector4d(p[3 * i], p[3 * i + 1], p[3 * i + 2], 1.0);
    lo = std::min(lo, w.x());
    hi = std::max(hi, w.x());
  }
  EXPECT_NEAR(lo, (240 - 512) * 6.0 / 1024, 0.02);
  EXPECT_NEAR(hi, (760 - 512) * 6.0 / 1024, 0.02);
}

TEST(SceneExportErrors, EmptySceneAndUnknownFormat) {
  EXPECT_THROW(export_scene(Scene{}, MeshFormat::glb), InvalidOperation);
  EXPECT_THROW(mesh_format_for("model.fbx"), InvalidInput);
  EXPECT_EQ(mesh_format_for("MODEL.GLB"), MeshFormat::glb);
}

}  // namespace
}  // namespace inkshape::core
