#include "inkshape/core/contour/embedding.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

struct SpringSystem {
  std::vector<int> nodes;                          // surface vertices
  std::map<int, int> index;                        // surface vertex -> node
  std::vector<std::pair<int, int>> order;          // (front, back) nodes
  std::vector<std::tuple<int, int, double>> pull;  // zero-rest-length springs (node, node, constant)
  int node(int v) {
    const auto [it, added] = index.emplace(v, static_cast<int>(nodes.size()));
    if (added) nodes.push_back(v);
    return it->second;
  }
};

/// The cluster vertices and their springs (seed §3.6, §3.6.1): over every drawing vertex and the
/// middle point of every edge chain.
SpringSystem spring_system(const LabeledDrawing& d, const Paneling& p, const EmbeddingOptions& o) {
  SpringSystem s;
  for (const auto& clusters : p.vertex_clusters)
    for (int v : clusters) s.node(v);
  for (const auto& copies : p.edge_copies)
    for (const auto& chain : copies) {
      const std::size_t mid = chain.size() / 2;
      const int a = s.node(chain.front()), m = s.node(chain[mid]), b = s.node(chain.back());
      s.pull.emplace_back(a, m, o.inter_stack);
      s.pull.emplace_back(m, b, o.inter_stack);
    }
  for (const auto& [front, back] : p.order)
    if (s.index.count(front) && s.index.count(back)) s.order.emplace_back(s.index.at(front), s.index.at(back));
  std::vector<int> junction_nodes;
  for (std::size_t v = 0; v < d.vertices.size(); ++v)
    if (d.vertices[v].kind != VertexKind::loop)
      for (int c : p.vertex_clusters[v]) junction_nodes.push_back(s.index.at(c));
  for (std::size_t v = 0; v < d.vertices.size(); ++v)
    if (d.vertices[v].kind == VertexKind::loop)
      for (int c : p.vertex_clusters[v])
        for (int j : junction_nodes)
          s.pull.emplace_back(s.index.at(c), j, o.loop_spring / static_cast<double>(junction_nodes.size()));
  return s;
}

/// The spring system's energy: sum k/2 (z_a - z_b)^2 + sum C e^(max(0, 1 - d)), d = z_front - z_back
/// (the potential of the seed's forces, the ordering force C e^(1 - d) acting while d < 1), plus a
/// tiny pull to 0 that fixes the free translation. It is convex, with a kink where an ordering
/// spring lets go at d = 1.
double spring_energy(const SpringSystem& s, const EmbeddingOptions& o, const Eigen::VectorXd& z) {
  double e = 0.5e-6 * z.squaredNorm();
  for (const auto& [a, b, k] : s.pull) e += 0.5 * k * (z[a] - z[b]) * (z[a] - z[b]);
  for (const auto& [a, b] : s.order) e += o.order_force * std::exp(std::max(0.0, 1 - (z[a] - z[b])));
  return e;
}

/// The minimum of spring_energy by Newton's method with a backtracking line search: the minimum
/// often sits on the kink (an ordering spring just letting go), where plain Newton steps jump back
/// and forth across it for ever. Throws NumericalFailure when it has not converged within
/// max_newton_steps.
Eigen::VectorXd relax(const SpringSystem& s, const EmbeddingOptions& o) {
  const int n = static_cast<int>(s.nodes.size());
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  for (int step = 0; step < o.max_newton_steps; ++step) {
    Eigen::VectorXd g = 1e-6 * z;
    Eigen::MatrixXd h = 1e-6 * Eigen::MatrixXd::Identity(n, n);
    for (const auto& [a, b, k] : s.pull) {
      const double f = k * (z[a] - z[b]);
      g[a] += f, g[b] -= f;
      h(a, a) += k, h(b, b) += k, h(a, b) -= k, h(b, a) -= k;
    }
    for (const auto& [a, b] : s.order) {
      const double d = z[a] - z[b];
      if (d >= 1) continue;
      const double f = o.order_force * std::exp(1 - d);
      g[a] -= f, g[b] += f;
      h(a, a) += f, h(b, b) += f, h(a, b) -= f, h(b, a) -= f;
    }
    const Eigen::VectorXd dz = h.ldlt().solve(-g);
    // The first try is capped so that the exponential cannot overflow; Armijo's condition then
    // halves it until the energy falls.
    double t = std::min(1.0, 0.5 / std::max(1e-12, dz.cwiseAbs().maxCoeff()));
    const double e0 = spring_energy(s, o, z), slope = g.dot(dz);
    while (t > 1e-12 && spring_energy(s, o, z + t * dz) > e0 + 1e-4 * t * slope) t /= 2;
    if (t <= 1e-12 || !(slope < 0)) return z;  // no step lowers the energy: this is its minimum
    z += t * dz;
    if (!z.allFinite()) throw NumericalFailure("embed_paneling: Newton's method left the finite numbers");
    if (t * dz.cwiseAbs().maxCoeff() < 1e-9) return z;
  }
  throw NumericalFailure("embed_paneling: Newton's method did not converge in " + std::to_string(o.max_newton_steps) +
                         " steps");
}

/// Depth along every edge copy, linear by arc length between its clusters.
void interpolate_edges(const PlanarTriangulation& t, const Paneling& p, const SpringSystem& s, const Eigen::VectorXd& z,
                       std::vector<double>& depth) {
  for (const auto& copies : p.edge_copies)
    for (const auto& chain : copies) {
      const std::size_t mid = chain.size() / 2;
      auto pos = [&](std::size_t j) {
        return t.points[static_cast<std::size_t>(p.point[static_cast<std::size_t>(chain[j])])];
      };
      for (const auto& [lo, hi] : {std::pair{std::size_t{0}, mid}, std::pair{mid, chain.size() - 1}}) {
        std::vector<double> len{0.0};
        for (std::size_t j = lo + 1; j <= hi; ++j) len.push_back(len.back() + (pos(j) - pos(j - 1)).norm());
        const double za = z[s.index.at(chain[lo])], zb = z[s.index.at(chain[hi])];
        for (std::size_t j = lo; j <= hi; ++j) {
          const double u = len.back() > 0 ? len[j - lo] / len.back() : 0.0;
          depth[static_cast<std::size_t>(chain[j])] = za + u * (zb - za);
        }
      }
    }
}

/// Harmonic extension over panel interiors with Floater's mean-value weights. The weights are
/// those of the plane's triangles, the same for every sheet over them: one system over the
/// triangulation's interior points, one right-hand side per sheet.
void harmonic_interiors(const PlanarTriangulation& t, const Paneling& p, std::vector<double>& depth) {
  std::vector<int> row(t.points.size(), -1);
  int m = 0, sheets = 0;
  for (std::size_t v = 0; v < p.vertex_count(); ++v)
    if (!p.on_contour[v] && row[static_cast<std::size_t>(p.point[v])] < 0)
      row[static_cast<std::size_t>(p.point[v])] = m++;
  for (int s : p.triangle_sheet) sheets = std::max(sheets, s + 1);
  if (m == 0) return;
  std::vector<Eigen::Triplet<double>> a;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, sheets);
  std::vector<std::pair<int, int>> unknown_at;  // (row, sheet) of surface vertices off the contours
  unknown_at.assign(p.vertex_count(), {-1, -1});
  for (std::size_t f = 0; f < p.triangles.size(); ++f) {
    const auto& tri = t.triangles[static_cast<std::size_t>(p.triangle_source[f])];
    const int sheet = p.triangle_sheet[f];
    const auto& surface = p.triangles[f];  // odd sheets have corners 1 and 2 swapped
    auto vertex_at = [&](int corner) { return sheet % 2 == 0 || corner == 0 ? surface[corner] : surface[3 - corner]; };
    for (int c = 0; c < 3; ++c) {
      const int r = row[static_cast<std::size_t>(tri[c])];
      if (r < 0) continue;
      unknown_at[static_cast<std::size_t>(vertex_at(c))] = {r, sheet};
      const Eigen::Vector2d& x = t.points[static_cast<std::size_t>(tri[c])];
      const int j = (c + 1) % 3, k = (c + 2) % 3;
      const Eigen::Vector2d xj = t.points[static_cast<std::size_t>(tri[j])] - x;
      const Eigen::Vector2d xk = t.points[static_cast<std::size_t>(tri[k])] - x;
      const double half_tan = std::tan(0.5 * std::acos(std::clamp(xj.normalized().dot(xk.normalized()), -1.0, 1.0)));
      for (const auto& [nb, len] : {std::pair{j, xj.norm()}, std::pair{k, xk.norm()}}) {
        const double w = half_tan / len;
        const int col = row[static_cast<std::size_t>(tri[nb])];
        if (sheet == 0) {
          a.emplace_back(r, r, w);
          if (col >= 0) a.emplace_back(r, col, -w);
        }
        if (col < 0) rhs(r, sheet) += w * depth[static_cast<std::size_t>(vertex_at(nb))];
      }
    }
  }
  Eigen::SparseMatrix<double> mat(m, m);
  mat.setFromTriplets(a.begin(), a.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(mat);
  if (lu.info() != Eigen::Success) throw NumericalFailure("embed_paneling: the harmonic extension is singular");
  const Eigen::MatrixXd z = lu.solve(rhs);
  for (std::size_t v = 0; v < p.vertex_count(); ++v)
    if (unknown_at[v].first >= 0) depth[v] = z(unknown_at[v].first, unknown_at[v].second);
}

}  // namespace

// seed §3.6.
std::vector<double> embed_paneling(const LabeledDrawing& d, const PlanarTriangulation& t, const Paneling& p,
                                   const EmbeddingOptions& o) {
  const SpringSystem s = spring_system(d, p, o);
  const Eigen::VectorXd z = relax(s, o);
  std::vector<double> depth(p.vertex_count(), 0.0);
  interpolate_edges(t, p, s, z, depth);
  harmonic_interiors(t, p, depth);
  return depth;
}

}  // namespace inkshape::core
