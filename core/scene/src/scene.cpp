#include "inkshape/core/scene/scene.h"

#include <algorithm>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

PartId Scene::add(Part part, const Eigen::Isometry3d& world, PartId parent) {
  if (!part.shape) throw InvalidOperation("a part needs a shape");
  if (parent != kNoPart && !contains(parent))
    throw InvalidOperation("no part " + std::to_string(parent) + " to attach to");
  part.id = next_id_++;
  part.parent = parent;
  part.children.clear();
  part.local = parent == kNoPart ? world : world_transform(parent).inverse() * world;
  if (parent != kNoPart) parts_.at(parent).children.push_back(part.id);
  const PartId id = part.id;
  parts_.emplace(id, std::move(part));
  return id;
}

void Scene::remove(PartId id) {
  const Part& p = part(id);
  const PartId parent = p.parent;
  const std::vector<PartId> children = p.children;
  for (PartId c : children) reparent(c, parent);
  if (parent != kNoPart) {
    auto& siblings = parts_.at(parent).children;
    siblings.erase(std::remove(siblings.begin(), siblings.end(), id), siblings.end());
  }
  parts_.erase(id);
}

const Part& Scene::part(PartId id) const {
  auto it = parts_.find(id);
  if (it == parts_.end()) throw InvalidOperation("no part " + std::to_string(id));
  return it->second;
}

Part& Scene::edit(PartId id) {
  auto it = parts_.find(id);
  if (it == parts_.end()) throw InvalidOperation("no part " + std::to_string(id));
  return it->second;
}

std::vector<PartId> Scene::ids() const {
  std::vector<PartId> out;
  for (const auto& [id, p] : parts_) out.push_back(id);
  return out;
}

Eigen::Isometry3d Scene::world_transform(PartId id) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (PartId p = id; p != kNoPart; p = part(p).parent) t = part(p).local * t;
  return t;
}

void Scene::set_world_transform(PartId id, const Eigen::Isometry3d& world) {
  Part& p = edit(id);
  p.local = p.parent == kNoPart ? world : world_transform(p.parent).inverse() * world;
}

void Scene::reparent(PartId child, PartId parent) {
  if (parent != kNoPart) {
    for (PartId a = parent; a != kNoPart; a = part(a).parent)
      if (a == child)
        throw InvalidOperation("part " + std::to_string(parent) + " is inside part " + std::to_string(child));
  }
  const Eigen::Isometry3d world = world_transform(child);
  Part& c = edit(child);
  if (c.parent != kNoPart) {
    auto& siblings = edit(c.parent).children;
    siblings.erase(std::remove(siblings.begin(), siblings.end(), child), siblings.end());
  }
  c.parent = parent;
  if (parent != kNoPart) edit(parent).children.push_back(child);
  set_world_transform(child, world);
}

Mesh Scene::world_mesh(PartId id) const { return part(id).mesh().transformed(world_transform(id)); }

std::vector<PartId> Scene::subtree(PartId id) const {
  std::vector<PartId> out = {id};
  for (std::size_t i = 0; i < out.size(); ++i)
    for (PartId c : part(out[i]).children) out.push_back(c);
  return out;
}

Eigen::Vector3d centre_of_mass(const Mesh& m) {
  double volume = 0.0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d &a = m.positions[t[0]], &b = m.positions[t[1]], &d = m.positions[t[2]];
    const double v = a.dot(b.cross(d)) / 6.0;  // signed volume of the tetrahedron with the origin
    volume += v;
    c += v * (a + b + d) / 4.0;
  }
  if (std::abs(volume) > 1e-15) return c / volume;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : m.positions) mean += p;
  return m.positions.empty() ? mean : Eigen::Vector3d(mean / static_cast<double>(m.positions.size()));
}

}  // namespace inkshape::core
