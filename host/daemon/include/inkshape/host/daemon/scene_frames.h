#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "inkshape/core/scene/scene.h"
#include "inkshape/protocol/protocol.h"

namespace inkshape::host {

/// A part as a mesh frame: its mesh in its own frame (float32) and its world transform.
protocol::MeshFrame mesh_frame(const core::Scene& scene, core::PartId id);
/// ... with another mesh in the part's frame (a preview of an edit in progress).
protocol::MeshFrame mesh_frame(const core::Scene& scene, core::PartId id, const core::Mesh& mesh);

/// A part's name as the exports write it and its colour, for viewers of protocol version 5.
protocol::PartInfo part_info(const core::Scene& scene, core::PartId id);

/// The viewer's camera frame (protocol version 4) as the session's camera, on `base`'s other
/// settings: its floats snapped to the nearest rotation; nothing when they are not one (to 1e-3).
std::optional<core::Camera> camera_from_frame(const protocol::ViewCamera& frame, const core::Camera& base);

/// What was last sent of a part: its shape, by identity (a shape is immutable and an edit makes
/// a new one, so comparing the pointer's owner says whether the mesh changed without reading it),
/// where it was and under which parent. A default one matches no part: the part is sent again.
struct PublishedPart {
  std::weak_ptr<const core::PartShape> shape;
  Eigen::Matrix4d world = Eigen::Matrix4d::Zero();
  core::PartId parent = core::kNoPart;
};

/// What changed between two publications of a scene: parts to (re)send and parts removed.
/// `published` holds what was last sent of each part and is updated. Constant time per part: a
/// pile of 50 parts hashed 3 MB of meshes for every stroke before.
struct SceneChanges {
  std::vector<core::PartId> changed;
  std::vector<core::PartId> removed;
};
SceneChanges scene_changes(const core::Scene& scene, std::map<core::PartId, PublishedPart>& published);

}  // namespace inkshape::host
