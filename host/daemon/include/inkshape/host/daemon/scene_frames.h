#pragma once

#include <cstdint>
#include <map>
#include <optional>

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

/// What changed between two publications of a scene: parts to (re)send and parts removed.
/// `published` maps each part to a fingerprint of what was last sent and is updated.
struct SceneChanges {
  std::vector<core::PartId> changed;
  std::vector<core::PartId> removed;
};
SceneChanges scene_changes(const core::Scene& scene, std::map<core::PartId, std::uint64_t>& published);

}  // namespace inkshape::host
