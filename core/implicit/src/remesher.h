#pragma once

// The remeshing of a mesh onto an implicit surface (docs/implicit_surfaces.md), private to
// core/implicit: OpenMesh's half-edge mesh and the Remesher that works on it.
// implicit_remeshing.cpp holds its sizing, splits, relaxation and projection,
// remesher_edge_operations.cpp its collapses and flips.
#include <atomic>
#include <cstddef>
#include <vector>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "inkshape/core/implicit/implicit_remeshing.h"

namespace inkshape::core::remeshing {

// OpenMesh is the half-edge structure the edge operations need; it stays in this folder's sources.
struct Traits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
  EdgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::PrevHalfedge);
};
using OMesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;
using VH = OMesh::VertexHandle;
using HH = OMesh::HalfedgeHandle;
using EH = OMesh::EdgeHandle;

inline Eigen::Vector3d eig(const OMesh::Point& p) { return {p[0], p[1], p[2]}; }
inline OMesh::Point om(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

class Remesher {
 public:
  Remesher(const ScalarField& field, const ImplicitRemeshOptions& o) : field_(field), o_(o) {
    m_.add_property(target_);
  }
  bool load(const Mesh& mesh);
  bool build(const Mesh& mesh, const std::vector<VH>& v);
  void run();
  Mesh result();
  std::size_t evaluations() const { return evaluations_.load(); }
  bool capped() const { return capped_; }

 private:
  void project(VH v, int steps);
  void project_all(int steps);
  void compute_sizing();
  double edge_target(HH h) const {
    return 0.5 * (m_.property(target_, m_.from_vertex_handle(h)) + m_.property(target_, m_.to_vertex_handle(h)));
  }
  double length(HH h) const { return (m_.point(m_.to_vertex_handle(h)) - m_.point(m_.from_vertex_handle(h))).norm(); }
  void split_long_edges();
  void count_valences();
  int& valence(VH v) { return valence_[static_cast<std::size_t>(v.idx())]; }
  bool link_condition(HH h);
  bool collapse_ok(HH h);
  void collapse(HH h);
  void remove_edge(HH h);
  void remove_loop(HH h0);
  bool flip_ok(EH e);
  void collapse_short_edges();
  void flip_edges();
  bool flip_folds(EH e) const;
  void relax();
  void compensate_chords();

  const ScalarField& field_;
  ImplicitRemeshOptions o_;
  OMesh m_;
  OpenMesh::VPropHandleT<double> target_;
  bool capped_ = false;
  std::vector<int> valence_;  // kept up to date through collapses and flips (OpenMesh walks the ring)
  std::atomic<std::size_t> evaluations_{0};
};

}  // namespace inkshape::core::remeshing
