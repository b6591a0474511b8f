#include "inkshape/host/daemon/scene_frames.h"

#include <cstring>

#include <Eigen/SVD>

#include "inkshape/core/io/scene_export.h"

namespace inkshape::host {

protocol::MeshFrame mesh_frame(const core::Scene& scene, core::PartId id) {
  return mesh_frame(scene, id, scene.part(id).mesh());
}

protocol::MeshFrame mesh_frame(const core::Scene& scene, core::PartId id, const core::Mesh& mesh) {
  const core::Part& p = scene.part(id);
  protocol::MeshFrame f;
  f.part = id;
  f.parent = p.parent;
  const Eigen::Matrix4d m = scene.world_transform(id).matrix();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) f.transform[static_cast<std::size_t>(c * 4 + r)] = static_cast<float>(m(r, c));
  f.positions.reserve(3 * mesh.positions.size());
  for (const Eigen::Vector3d& v : mesh.positions)
    for (int k = 0; k < 3; ++k) f.positions.push_back(static_cast<float>(v[k]));
  f.normals.reserve(3 * mesh.normals.size());
  for (const Eigen::Vector3d& v : mesh.normals)
    for (int k = 0; k < 3; ++k) f.normals.push_back(static_cast<float>(v[k]));
  f.indices.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) f.indices.insert(f.indices.end(), t.begin(), t.end());
  return f;
}

protocol::PartInfo part_info(const core::Scene& scene, core::PartId id) {
  return {id, core::export_name(scene.part(id)), protocol::part_colour(id)};
}

std::optional<core::Camera> camera_from_frame(const protocol::ViewCamera& c, const core::Camera& base) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = c.rotation[static_cast<std::size_t>(i)];
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d nearest = svd.matrixU() * svd.matrixV().transpose();
  if (!((r - nearest).norm() < 1e-3) || nearest.determinant() < 0) return std::nullopt;
  core::Camera camera = base;
  camera.view.rotation = nearest;
  camera.projection = c.projection == protocol::ViewCamera::Projection::perspective ? core::Projection::perspective
                                                                                    : core::Projection::orthographic;
  camera.eye_distance = c.eye_distance;
  return camera;
}

namespace {

/// Whether what was sent of the part is still what it is: its shape, parent and place.
bool still_as_sent(const PublishedPart& was, const core::Part& p, const Eigen::Matrix4d& world) {
  return core::same_shape(was.shape, p.shape) && was.parent == p.parent && was.world == world;
}

}  // namespace

SceneChanges scene_changes(const core::Scene& scene, std::map<core::PartId, PublishedPart>& published) {
  SceneChanges out;
  for (auto it = published.begin(); it != published.end();) {
    if (!scene.contains(it->first)) {
      out.removed.push_back(it->first);
      it = published.erase(it);
    } else {
      ++it;
    }
  }
  for (core::PartId id : scene.ids()) {
    const core::Part& p = scene.part(id);
    const Eigen::Matrix4d world = scene.world_transform(id).matrix();
    auto it = published.find(id);
    if (it != published.end() && still_as_sent(it->second, p, world)) continue;
    out.changed.push_back(id);
    published[id] = {p.shape, world, p.parent};
  }
  return out;
}

}  // namespace inkshape::host
