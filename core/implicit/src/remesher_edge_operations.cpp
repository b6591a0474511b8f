#include <algorithm>
#include <cmath>

#include "remesher.h"

namespace inkshape::core::remeshing {

bool Remesher::link_condition(HH h) {
  const VH from = m_.from_vertex_handle(h), to = m_.to_vertex_handle(h);
  const VH left = m_.to_vertex_handle(m_.next_halfedge_handle(h));
  const VH right = m_.to_vertex_handle(m_.next_halfedge_handle(m_.opposite_halfedge_handle(h)));
  if (left == right || valence(left) <= 3 || valence(right) <= 3) return false;
  VH ring[64];
  std::size_t n = 0;
  for (VH w : m_.vv_range(from)) {
    if (n == 64) return false;
    ring[n++] = w;
  }
  for (VH w : m_.vv_range(to)) {
    if (w == left || w == right) continue;
    if (std::find(ring, ring + n, w) != ring + n) return false;
  }
  return true;
}

bool Remesher::collapse_ok(HH h) {
  const VH from = m_.from_vertex_handle(h), to = m_.to_vertex_handle(h);
  const OMesh::Point q = m_.point(to);
  const double limit = 4.0 / 3.0 * m_.property(target_, to);
  for (VH w : m_.vv_range(from))  // the cheapest test first: most refusals are for length
    if (w != to && (m_.point(w) - q).sqrnorm() > limit * limit) return false;
  if (!link_condition(h)) return false;
  for (HH fh : m_.voh_range(from)) {
    if (m_.is_boundary(fh)) continue;
    const VH b = m_.to_vertex_handle(fh), c = m_.to_vertex_handle(m_.next_halfedge_handle(fh));
    if (b == to || c == to) continue;  // the two faces the collapse removes
    const OMesh::Point before = (m_.point(b) - m_.point(from)) % (m_.point(c) - m_.point(from));
    const OMesh::Point after = (m_.point(b) - q) % (m_.point(c) - q);
    if ((before | after) <= 0.0) return false;
  }
  return true;
}

/// Collapses h's from-vertex into its to-vertex, OpenMesh's collapse for a closed triangle mesh:
/// without a boundary there is no outgoing half-edge to adjust, which was most of its cost.
void Remesher::collapse(HH h) {
  const HH h1 = m_.next_halfedge_handle(h);
  const HH o1 = m_.next_halfedge_handle(m_.opposite_halfedge_handle(h));
  remove_edge(h);
  if (m_.next_halfedge_handle(m_.next_halfedge_handle(h1)) == h1) remove_loop(m_.next_halfedge_handle(h1));
  if (m_.next_halfedge_handle(m_.next_halfedge_handle(o1)) == o1) remove_loop(o1);
}

/// Removes h's edge: its from-vertex's half-edges now point at its to-vertex, and the two faces
/// beside it become two-sided loops.
void Remesher::remove_edge(HH h) {
  const HH hn = m_.next_halfedge_handle(h), hp = m_.prev_halfedge_handle(h);
  const HH o = m_.opposite_halfedge_handle(h);
  const HH on = m_.next_halfedge_handle(o), op = m_.prev_halfedge_handle(o);
  const VH vh = m_.to_vertex_handle(h), vo = m_.to_vertex_handle(o);
  for (HH in : m_.vih_range(vo)) m_.set_vertex_handle(in, vh);
  m_.set_next_halfedge_handle(hp, hn);
  m_.set_next_halfedge_handle(op, on);
  m_.set_halfedge_handle(m_.face_handle(h), hn);
  m_.set_halfedge_handle(m_.face_handle(o), on);
  if (m_.halfedge_handle(vh) == o) m_.set_halfedge_handle(vh, hn);
  m_.set_halfedge_handle(vo, HH());
  m_.status(m_.edge_handle(h)).set_deleted(true);
  m_.status(vo).set_deleted(true);
  m_.status(h).set_deleted(true);
  m_.status(o).set_deleted(true);
}

/// Removes the two-sided face of h and h's next, merging their edges into one.
void Remesher::remove_loop(HH h0) {
  const HH h1 = m_.next_halfedge_handle(h0);
  const HH o0 = m_.opposite_halfedge_handle(h0), o1 = m_.opposite_halfedge_handle(h1);
  const VH v0 = m_.to_vertex_handle(h0), v1 = m_.to_vertex_handle(h1);
  const auto fh = m_.face_handle(h0), fo = m_.face_handle(o0);
  m_.set_next_halfedge_handle(h1, m_.next_halfedge_handle(o0));
  m_.set_next_halfedge_handle(m_.prev_halfedge_handle(o0), h1);
  m_.set_face_handle(h1, fo);
  m_.set_halfedge_handle(v0, h1);
  m_.set_halfedge_handle(v1, o1);
  if (m_.halfedge_handle(fo) == o0) m_.set_halfedge_handle(fo, h1);
  m_.set_halfedge_handle(fh, HH());
  m_.status(fh).set_deleted(true);
  m_.status(m_.edge_handle(h0)).set_deleted(true);
  m_.status(h0).set_deleted(true);
  m_.status(o0).set_deleted(true);
}

void Remesher::count_valences() {
  valence_.assign(m_.n_vertices(), 0);
  for (auto h : m_.halfedges()) ++valence(m_.to_vertex_handle(h));
}

void Remesher::collapse_short_edges() {
  count_valences();
  auto collapse = [&](HH h) {
    const VH from = m_.from_vertex_handle(h), to = m_.to_vertex_handle(h);
    const VH left = m_.to_vertex_handle(m_.next_halfedge_handle(h));
    const VH right = m_.to_vertex_handle(m_.next_halfedge_handle(m_.opposite_halfedge_handle(h)));
    valence(to) += valence(from) - 4;
    --valence(left), --valence(right);
    valence(from) = 0;
    this->collapse(h);
  };
  for (EH e : m_.edges()) {
    if (m_.status(e).deleted()) continue;
    HH h = m_.halfedge_handle(e, 0);
    if (length(h) >= 4.0 / 5.0 * edge_target(h)) continue;
    // Collapse the vertex of higher valence away first, which keeps valences near 6.
    if (valence(m_.from_vertex_handle(h)) < valence(m_.to_vertex_handle(h))) h = m_.opposite_halfedge_handle(h);
    if (collapse_ok(h))
      collapse(h);
    else if (collapse_ok(m_.opposite_halfedge_handle(h)))
      collapse(m_.opposite_halfedge_handle(h));
  }
}

/// A flip of e makes an edge that does not exist yet between two corners of valence above 3
/// (OpenMesh's is_flip_ok, without its property lookups).
bool Remesher::flip_ok(EH e) {
  const HH h = m_.halfedge_handle(e, 0), o = m_.halfedge_handle(e, 1);
  const VH c = m_.to_vertex_handle(m_.next_halfedge_handle(h)), d = m_.to_vertex_handle(m_.next_halfedge_handle(o));
  if (c == d || valence(m_.to_vertex_handle(h)) <= 3 || valence(m_.to_vertex_handle(o)) <= 3) return false;
  for (VH w : m_.vv_range(c))
    if (w == d) return false;
  return true;
}

/// A flip of e would make a face turn against the surface's normals at its corners.
bool Remesher::flip_folds(EH e) const {
  const HH h = m_.halfedge_handle(e, 0), o = m_.halfedge_handle(e, 1);
  const VH a = m_.to_vertex_handle(h), b = m_.to_vertex_handle(o);
  const VH c = m_.to_vertex_handle(m_.next_halfedge_handle(h)), d = m_.to_vertex_handle(m_.next_halfedge_handle(o));
  // After the flip the faces are (c, d, b) ... as oriented: (a, c, d) and (b, d, c).
  const OMesh::Point n1 = (m_.point(c) - m_.point(a)) % (m_.point(d) - m_.point(a));
  const OMesh::Point n2 = (m_.point(d) - m_.point(b)) % (m_.point(c) - m_.point(b));
  const OMesh::Normal n = m_.normal(a) + m_.normal(b) + m_.normal(c) + m_.normal(d);
  return (n1 | n) <= 0.0 || (n2 | n) <= 0.0;
}

void Remesher::flip_edges() {
  count_valences();
  auto val = [&](VH v) -> int& { return valence(v); };
  auto deviation = [&](VH v, int change) { return std::abs(val(v) + change - 6); };
  for (EH e : m_.edges()) {
    if (m_.status(e).deleted() || !flip_ok(e)) continue;
    const HH h = m_.halfedge_handle(e, 0), o = m_.halfedge_handle(e, 1);
    const VH a = m_.to_vertex_handle(h), b = m_.to_vertex_handle(o);
    const VH c = m_.to_vertex_handle(m_.next_halfedge_handle(h)), d = m_.to_vertex_handle(m_.next_halfedge_handle(o));
    const int before = deviation(a, 0) + deviation(b, 0) + deviation(c, 0) + deviation(d, 0);
    const int after = deviation(a, -1) + deviation(b, -1) + deviation(c, 1) + deviation(d, 1);
    if (after >= before || flip_folds(e)) continue;
    m_.flip(e);
    --val(a), --val(b), ++val(c), ++val(d);
  }
}

/// One step of tangential relaxation: each vertex toward the centroid of its ring, in its tangent
/// plane (the projection then puts it back on the surface).

}  // namespace inkshape::core::remeshing
