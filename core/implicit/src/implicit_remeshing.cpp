#include "inkshape/core/implicit/implicit_remeshing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "parallel_runs.h"
#include "remesher.h"

namespace inkshape::core::remeshing {

namespace {

/// Pairs the directed edges of a triangle mesh into edges: each corner's edge is bucketed under
/// its lower vertex (a counting sort), and the few in a bucket are matched by their higher one.
/// Gives (corner, twin corner) per edge, or nothing when an edge has other than two faces.
std::optional<std::vector<std::array<std::uint32_t, 2>>> pair_edges(const Mesh& mesh) {
  const std::size_t nc = 3 * mesh.triangles.size(), nv = mesh.positions.size();
  auto ends = [&](std::size_t c) {
    const std::uint32_t a = mesh.triangles[c / 3][c % 3], b = mesh.triangles[c / 3][(c + 1) % 3];
    return std::pair{std::min(a, b), std::max(a, b)};
  };
  std::vector<std::uint32_t> first(nv + 1, 0);
  for (std::size_t c = 0; c < nc; ++c) ++first[ends(c).first + 1];
  for (std::size_t i = 0; i < nv; ++i) first[i + 1] += first[i];
  std::vector<std::pair<std::uint32_t, std::uint32_t>> bucket(nc);  // (higher vertex, corner)
  std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
  for (std::size_t c = 0; c < nc; ++c) bucket[fill[ends(c).first]++] = {ends(c).second, static_cast<std::uint32_t>(c)};
  std::vector<std::array<std::uint32_t, 2>> edges;
  edges.reserve(nc / 2);
  for (std::size_t i = 0; i < nv; ++i) {
    const auto b = bucket.begin() + first[i], e = bucket.begin() + first[i + 1];
    std::sort(b, e);
    for (auto it = b; it != e; it += 2) {
      if (it + 1 == e || (it + 1)->first != it->first || (it + 2 != e && (it + 2)->first == it->first))
        return std::nullopt;  // an edge with one face, or with three or more
      edges.push_back({it->second, (it + 1)->second});
    }
  }
  return edges;
}


}  // namespace

bool Remesher::load(const Mesh& mesh) {
  std::vector<VH> v;
  v.reserve(mesh.positions.size());
  // Room for the splits of the first iterations, which would otherwise grow every property array.
  const std::size_t nv = 4 * mesh.positions.size() + 1024;
  m_.reserve(nv, 3 * nv, 2 * nv);
  for (const Eigen::Vector3d& p : mesh.positions) v.push_back(m_.add_vertex(om(p)));
  if (!build(mesh, v)) return false;
  // The polygonizer's vertices are on the surface with the gradient as normal; others are put there.
  if (mesh.normals.size() == mesh.positions.size()) {
    for (std::size_t i = 0; i < v.size(); ++i) m_.set_normal(v[i], om(mesh.normals[i]));
  } else {
    project_all(4);
  }
  return !mesh.triangles.empty();
}

/// Builds the half-edge structure of a closed triangle mesh directly from its paired edges, the
/// elements allocated at once: OpenMesh's add_face, made for open and non-manifold fans, cost a
/// sixth of the remeshing. False unless the mesh is a closed, oriented 2-manifold.
bool Remesher::build(const Mesh& mesh, const std::vector<VH>& v) {
  const std::size_t nf = mesh.triangles.size();
  for (const auto& t : mesh.triangles)
    for (std::size_t i = 0; i < 3; ++i)
      if (t[i] >= v.size() || t[i] == t[(i + 1) % 3]) return false;
  const auto edges = pair_edges(mesh);
  if (!edges) return false;
  std::vector<HH> h(3 * nf);
  m_.resize(v.size(), edges->size(), nf);
  auto start = [&](std::uint32_t c) { return mesh.triangles[c / 3][c % 3]; };
  auto end = [&](std::uint32_t c) { return mesh.triangles[c / 3][(c + 1) % 3]; };
  for (std::size_t e = 0; e < edges->size(); ++e) {
    const auto [c0, c1] = (*edges)[e];
    if (start(c0) != end(c1)) return false;  // both faces run the edge one way: not oriented
    const OpenMesh::EdgeHandle eh(static_cast<int>(e));
    m_.set_vertex_handle(m_.halfedge_handle(eh, 0), v[end(c0)]);  // half-edge 0 is corner c0's
    m_.set_vertex_handle(m_.halfedge_handle(eh, 1), v[start(c0)]);
    h[c0] = m_.halfedge_handle(eh, 0);
    h[c1] = m_.halfedge_handle(eh, 1);
  }
  for (std::size_t f = 0; f < nf; ++f) {
    const OpenMesh::FaceHandle fh(static_cast<int>(f));
    m_.set_halfedge_handle(fh, h[3 * f]);
    for (std::size_t i = 0; i < 3; ++i) {
      m_.set_face_handle(h[3 * f + i], fh);
      m_.set_next_halfedge_handle(h[3 * f + i], h[3 * f + (i + 1) % 3]);
      m_.set_halfedge_handle(m_.from_vertex_handle(h[3 * f + i]), h[3 * f + i]);
    }
  }
  std::vector<int> outgoing(v.size(), 0);
  for (std::size_t c = 0; c < 3 * nf; ++c) ++outgoing[start(static_cast<std::uint32_t>(c))];
  for (std::size_t i = 0; i < v.size(); ++i) {  // each vertex's faces make one fan, not two
    int fan = 0;
    if (outgoing[i] > 0)
      for (VH w : m_.vv_range(v[i])) fan += w.is_valid() ? 1 : 0;
    if (fan == 0 || fan != outgoing[i]) return false;
  }
  return true;
}

/// Newton steps along the gradient onto the zero set; the normal becomes the gradient's direction.
/// Once a step is below 1e-7 of the shortest edge the gradient it was taken with is the normal
/// (it moved the point by less than that): no evaluation is spent on it again.
void Remesher::project(VH v, int steps) {
  Eigen::Vector3d x = eig(m_.point(v)), g;
  bool converged = false;
  std::size_t used = 0;
  for (int i = 0; i < steps && !converged; ++i) {
    const double f = field_.value_and_gradient(x, g);
    ++used;
    const double gg = g.squaredNorm();
    if (!(gg > 1e-24) || !std::isfinite(f)) break;
    const Eigen::Vector3d step = f * g / gg;
    x -= step;
    converged = step.norm() < 1e-7 * o_.min_edge;
  }
  if (!converged) {
    field_.value_and_gradient(x, g);
    ++used;
  }
  evaluations_ += used;
  m_.set_point(v, om(x));
  if (g.squaredNorm() > 0) m_.set_normal(v, om(g.normalized()));
}

void Remesher::project_all(int steps) {
  const std::size_t n = m_.n_vertices();
  parallel_runs(n, static_cast<unsigned>(std::max(0, o_.threads)), [&](unsigned, std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      const VH v(static_cast<int>(i));
      if (!m_.status(v).deleted()) project(v, steps);
    }
  });
}

/// The target edge length at each vertex from the largest normal curvature along its edges,
/// |n_i - n_j| / |p_i - p_j| with the field's normals, averaged once over the ring.
void Remesher::compute_sizing() {
  std::vector<double> k(m_.n_vertices(), 0.0);
  for (VH v : m_.vertices())
    for (VH w : m_.vv_range(v)) {
      const double d = (m_.point(w) - m_.point(v)).norm();
      if (d > 0)
        k[static_cast<std::size_t>(v.idx())] =
            std::max(k[static_cast<std::size_t>(v.idx())], (m_.normal(w) - m_.normal(v)).norm() / d);
    }
  const double e = o_.max_error;
  for (VH v : m_.vertices()) {
    double sum = k[static_cast<std::size_t>(v.idx())];
    int count = 1;
    for (VH w : m_.vv_range(v)) sum += k[static_cast<std::size_t>(w.idx())], ++count;
    const double kv = sum / count;
    double l = o_.max_edge;
    if (kv > 0) {
      const double s = 6.0 * e / kv - 3.0 * e * e;
      l = s > 0 ? std::sqrt(s) : o_.min_edge;
    }
    m_.property(target_, v) = std::clamp(l, o_.min_edge, o_.max_edge);
  }
}

void Remesher::split_long_edges() {
  for (int pass = 0; pass < 10; ++pass) {
    bool any = false;
    for (EH e : m_.edges()) {
      if (m_.n_faces() >= o_.max_triangles) {  // faces of collapses are not counted off yet
        capped_ = true;
        return;
      }
      const HH h = m_.halfedge_handle(e, 0);
      const double t = edge_target(h);
      if (length(h) <= 4.0 / 3.0 * t) continue;
      const OMesh::Point mid = 0.5 * (m_.point(m_.from_vertex_handle(h)) + m_.point(m_.to_vertex_handle(h)));
      const OMesh::Normal n = (m_.normal(m_.from_vertex_handle(h)) + m_.normal(m_.to_vertex_handle(h))).normalized();
      const VH v = m_.split(e, mid);
      m_.set_normal(v, n);
      m_.property(target_, v) = t;
      project(v, 1);
      any = true;
    }
    if (!any) break;
  }
}

/// Collapsing h (its from-vertex into its to-vertex) keeps the mesh a manifold, makes no edge
/// longer than 4/3 of its target and turns no face over.
/// The link condition of a closed triangle mesh (Dey et al.): the two ends of the edge share no
/// neighbour but the corners opposite it, so the collapse leaves a manifold. Written out because
/// OpenMesh's is_collapse_ok looks its status property up by name on every call.
void Remesher::relax() {
  std::vector<OMesh::Point> update(m_.n_vertices(), OMesh::Point(0, 0, 0));
  for (VH v : m_.vertices()) {
    OMesh::Point c(0, 0, 0);
    double w = 0;
    for (VH x : m_.vv_range(v)) {
      const double wx = m_.property(target_, x);
      c += wx * m_.point(x);
      w += wx;
    }
    if (w <= 0) continue;
    OMesh::Point u = c / w - m_.point(v);
    const OMesh::Normal& n = m_.normal(v);
    u -= n * (u | n);
    update[static_cast<std::size_t>(v.idx())] = u;
  }
  for (VH v : m_.vertices()) m_.set_point(v, m_.point(v) + update[static_cast<std::size_t>(v.idx())]);
}

void Remesher::run() {
  for (int i = 0; i < o_.iterations; ++i) {
    compute_sizing();
    split_long_edges();
    collapse_short_edges();
    flip_edges();
    relax();
    project_all(i + 1 == o_.iterations ? 6 : 2);
  }
  if (o_.max_offset > 0) compensate_chords();
}

/// Moves each vertex out along its normal by two thirds of the mean sagitta of its edges' chords
/// (L * angle / 8 between the normals at their ends), at most max_offset: a triangle lies inside
/// a convex surface by up to its chords' sagitta, so vertices exactly on the surface make a mesh
/// that is too small by two thirds of it on average (a parabola's mean), which is what a
/// silhouette shows. The offset makes the mesh's mean deviation from the surface about zero.
void Remesher::compensate_chords() {
  std::vector<double> sum(m_.n_vertices(), 0.0);
  std::vector<int> count(m_.n_vertices(), 0);
  for (EH e : m_.edges()) {
    const HH h = m_.halfedge_handle(e, 0);
    const VH a = m_.from_vertex_handle(h), b = m_.to_vertex_handle(h);
    const double angle = std::acos(std::clamp(m_.normal(a) | m_.normal(b), -1.0, 1.0));
    const double sagitta = length(h) * angle / 8.0;
    for (VH v : {a, b}) sum[static_cast<std::size_t>(v.idx())] += sagitta, ++count[static_cast<std::size_t>(v.idx())];
  }
  for (VH v : m_.vertices()) {
    const std::size_t i = static_cast<std::size_t>(v.idx());
    if (count[i] == 0) continue;
    const double offset = std::min(o_.max_offset, 2.0 / 3.0 * sum[i] / count[i]);
    m_.set_point(v, m_.point(v) + offset * m_.normal(v));
  }
}

/// The live vertices and faces, renumbered: collapsed elements are skipped here rather than
/// removed with OpenMesh's garbage collection, which cost a sixth of the whole remeshing.
Mesh Remesher::result() {
  Mesh out;
  std::vector<std::uint32_t> index(m_.n_vertices(), 0);
  out.positions.reserve(m_.n_vertices());
  out.normals.reserve(m_.n_vertices());
  for (VH v : m_.vertices()) {  // OpenMesh's ranges skip deleted elements
    index[static_cast<std::size_t>(v.idx())] = static_cast<std::uint32_t>(out.positions.size());
    out.positions.push_back(eig(m_.point(v)));
    out.normals.push_back(eig(m_.normal(v)));
  }
  out.triangles.reserve(m_.n_faces());
  for (auto f : m_.faces()) {
    std::array<std::uint32_t, 3> t{};
    std::size_t k = 0;
    for (VH v : m_.fv_range(f)) t[k++] = index[static_cast<std::size_t>(v.idx())];
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace inkshape::core::remeshing

namespace inkshape::core {

ImplicitRemeshing remesh_on_implicit(const Mesh& mesh, const ScalarField& field, const ImplicitRemeshOptions& o) {
  remeshing::Remesher r(field, o);
  if (!r.load(mesh)) return {mesh, false, false, 0};
  r.run();
  return {r.result(), true, r.capped(), r.evaluations()};
}

}  // namespace inkshape::core
