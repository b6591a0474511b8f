#include "inkshape/core/completion/labeled_drawing.h"

#include <algorithm>
#include <string>

#include "inkshape/core/geometry/plane.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

// A point where a chain is cut: a tee ending on it, at parameter t of segment `segment`.
struct Cut {
  std::size_t segment;
  double t;
  int vertex;
};

/// Every endpoint in exactly one hidden contour, which leaves a contour's end and arrives at a
/// contour's start. Throws InvalidInput otherwise.
void check_hidden_pairing(const ContourJunctions& j, const std::vector<HiddenContour>& hidden) {
  const std::size_t n = j.endpoints.size();
  std::vector<int> leaving(n, -1), arriving(n, -1);
  for (std::size_t h = 0; h < hidden.size(); ++h) {
    const int f = hidden[h].from, t = hidden[h].to;
    if (f < 0 || t < 0 || static_cast<std::size_t>(f) >= n || static_cast<std::size_t>(t) >= n ||
        leaving[static_cast<std::size_t>(f)] >= 0 || arriving[static_cast<std::size_t>(t)] >= 0 ||
        j.endpoints[static_cast<std::size_t>(f)].at_start || !j.endpoints[static_cast<std::size_t>(t)].at_start)
      throw InvalidInput("label_drawing: hidden contour " + std::to_string(h) +
                         " does not join a contour's end to a contour's start");
    leaving[static_cast<std::size_t>(f)] = static_cast<int>(h);
    arriving[static_cast<std::size_t>(t)] = static_cast<int>(h);
  }
  for (std::size_t e = 0; e < n; ++e)
    if ((j.endpoints[e].at_start ? arriving[e] : leaving[e]) < 0)
      throw InvalidInput("label_drawing: endpoint " + std::to_string(e) + " has no hidden continuation");
}

/// The tees that end on chain c, in order along it.
std::vector<Cut> tee_cuts(const ContourJunctions& j, std::size_t c, const std::vector<int>& endpoint_vertex) {
  const auto& q = j.chains[c].points;
  std::vector<Cut> cuts;
  for (std::size_t e = 0; e < j.endpoints.size(); ++e) {
    const ContourEndpoint& p = j.endpoints[e];
    if (p.kind != EndpointKind::tee || p.touched_chain != static_cast<int>(c)) continue;
    cuts.push_back({p.touched_segment,
                    plane::segment_parameter(q[p.touched_segment], q[(p.touched_segment + 1) % q.size()], p.position),
                    endpoint_vertex[e]});
  }
  std::sort(cuts.begin(), cuts.end(),
            [](const Cut& l, const Cut& r) { return l.segment != r.segment ? l.segment < r.segment : l.t < r.t; });
  return cuts;
}

Eigen::Vector2d point_at(const std::vector<Eigen::Vector2d>& q, const Cut& k) {
  return q[k.segment] + k.t * (q[(k.segment + 1) % q.size()] - q[k.segment]);
}

/// The edges of a closed chain between consecutive tees, or one loop edge through a vertex of
/// its own (seed §3.6.1) when no tee ends on it.
void closed_chain_edges(LabeledDrawing& d, const std::vector<Eigen::Vector2d>& q, const std::vector<Cut>& cuts) {
  if (cuts.empty()) {
    const int v = static_cast<int>(d.vertices.size());
    d.vertices.push_back({VertexKind::loop, q.front()});
    DrawingEdge e;
    e.points = q;
    e.points.push_back(q.front());
    e.from = e.to = v;
    d.edges.push_back(std::move(e));
    return;
  }
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    const Cut& a = cuts[k];
    const Cut& b = cuts[(k + 1) % cuts.size()];
    DrawingEdge e;
    e.points.push_back(point_at(q, a));
    // Points strictly after a and up to b, wrapping around the loop.
    std::size_t i = (a.segment + 1) % q.size();
    const bool same = k + 1 == cuts.size() ? false : b.segment == a.segment;
    if (!same || cuts.size() == 1) {
      while (true) {
        e.points.push_back(q[i]);
        if (i == b.segment) break;
        i = (i + 1) % q.size();
      }
    }
    e.points.push_back(point_at(q, b));
    e.from = a.vertex;
    e.to = b.vertex;
    d.edges.push_back(std::move(e));
  }
}

/// The edges of an open chain from its start through the tees on it to its end.
void open_chain_edges(LabeledDrawing& d, const ContourJunctions& j, std::size_t c, const std::vector<Cut>& cuts,
                      const std::vector<int>& endpoint_vertex) {
  const auto& q = j.chains[c].points;
  int start_vertex = -1, end_vertex = -1;
  for (std::size_t e = 0; e < j.endpoints.size(); ++e)
    if (j.endpoints[e].chain == static_cast<int>(c))
      (j.endpoints[e].at_start ? start_vertex : end_vertex) = endpoint_vertex[e];
  std::vector<Cut> all;
  all.push_back({0, 0.0, start_vertex});
  all.insert(all.end(), cuts.begin(), cuts.end());
  all.push_back({q.size() - 2, 1.0, end_vertex});
  for (std::size_t k = 0; k + 1 < all.size(); ++k) {
    const Cut& a = all[k];
    const Cut& b = all[k + 1];
    DrawingEdge e;
    e.points.push_back(k == 0 ? d.vertices[static_cast<std::size_t>(start_vertex)].position : point_at(q, a));
    for (std::size_t i = a.segment + 1; i <= b.segment; ++i) e.points.push_back(q[i]);
    e.points.push_back(k + 2 == all.size() ? d.vertices[static_cast<std::size_t>(end_vertex)].position
                                           : point_at(q, b));
    e.from = a.vertex;
    e.to = b.vertex;
    d.edges.push_back(std::move(e));
  }
}

/// The hidden edges (with their hidden cusps), linked from the chain that ends at `from` to the
/// chain that starts at `to`.
void add_hidden_edges(LabeledDrawing& d, const ContourJunctions& j, const std::vector<HiddenContour>& hidden,
                      const std::vector<int>& endpoint_vertex, const std::vector<int>& chain_first,
                      const std::vector<int>& chain_last) {
  for (const HiddenContour& h : hidden) {
    const std::size_t first = d.edges.size();
    int at = endpoint_vertex[static_cast<std::size_t>(h.from)];
    for (std::size_t k = 0; k < h.pieces.size(); ++k) {
      DrawingEdge e;
      e.points = h.pieces[k].sample(32);
      e.label = h.labels[k];
      e.hidden = true;
      e.from = at;
      if (k + 1 < h.pieces.size()) {
        at = static_cast<int>(d.vertices.size());
        d.vertices.push_back({VertexKind::hidden_cusp, h.pieces[k].p[3]});
      } else {
        at = endpoint_vertex[static_cast<std::size_t>(h.to)];
      }
      e.to = at;
      e.next = k + 1 < h.pieces.size()
                   ? static_cast<int>(d.edges.size() + 1)
                   : chain_first[static_cast<std::size_t>(j.endpoints[static_cast<std::size_t>(h.to)].chain)];
      d.edges.push_back(std::move(e));
    }
    d.edges[static_cast<std::size_t>(
                chain_last[static_cast<std::size_t>(j.endpoints[static_cast<std::size_t>(h.from)].chain)])]
        .next = static_cast<int>(first);
  }
}

}  // namespace

// seed §3.4.4.
LabeledDrawing label_drawing(const ContourJunctions& j, const std::vector<HiddenContour>& hidden) {
  LabeledDrawing d;
  std::vector<int> endpoint_vertex;
  for (const ContourEndpoint& p : j.endpoints) {
    endpoint_vertex.push_back(static_cast<int>(d.vertices.size()));
    d.vertices.push_back({p.kind == EndpointKind::tee ? VertexKind::tee : VertexKind::visible_cusp, p.position});
  }
  check_hidden_pairing(j, hidden);
  // Visible edges: every chain cut at the tees that end on it, linked along the chain.
  std::vector<int> chain_first(j.chains.size(), -1), chain_last(j.chains.size(), -1);
  for (std::size_t c = 0; c < j.chains.size(); ++c) {
    const std::vector<Cut> cuts = tee_cuts(j, c, endpoint_vertex);
    const std::size_t first_edge = d.edges.size();
    if (j.chains[c].closed)
      closed_chain_edges(d, j.chains[c].points, cuts);
    else
      open_chain_edges(d, j, c, cuts, endpoint_vertex);
    chain_first[c] = static_cast<int>(first_edge);
    chain_last[c] = static_cast<int>(d.edges.size()) - 1;
    for (std::size_t k = first_edge; k + 1 < d.edges.size(); ++k) d.edges[k].next = static_cast<int>(k + 1);
    if (j.chains[c].closed) d.edges.back().next = static_cast<int>(first_edge);
  }
  add_hidden_edges(d, j, hidden, endpoint_vertex, chain_first, chain_last);
  return d;
}

}  // namespace inkshape::core
