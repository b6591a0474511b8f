#include "visible_contours.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace inkshape::core::test_oracle {

SurfaceMesh torus_like(const std::function<Eigen::Vector3d(double, double)>& f, int nu, int nv) {
  SurfaceMesh m;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) m.p.push_back(f(2 * M_PI * i / nu, 2 * M_PI * j / nv));
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const int a = i * nv + j, b = ((i + 1) % nu) * nv + j, c = ((i + 1) % nu) * nv + (j + 1) % nv,
                d = i * nv + (j + 1) % nv;
      m.t.push_back({a, b, c});
      m.t.push_back({a, c, d});
    }
  compute_normals(m);
  return m;
}

SurfaceMesh sphere_like(const std::function<Eigen::Vector3d(double, double)>& f, int nt, int np) {
  SurfaceMesh m;
  m.p.push_back(f(0, -M_PI / 2));
  for (int j = 1; j < np; ++j)
    for (int i = 0; i < nt; ++i) m.p.push_back(f(2 * M_PI * i / nt, -M_PI / 2 + M_PI * j / np));
  m.p.push_back(f(0, M_PI / 2));
  const int top = static_cast<int>(m.p.size()) - 1;
  auto ring = [&](int j, int i) { return 1 + (j - 1) * nt + (i % nt); };
  for (int i = 0; i < nt; ++i) m.t.push_back({0, ring(1, i + 1), ring(1, i)});
  for (int j = 1; j + 1 < np; ++j)
    for (int i = 0; i < nt; ++i) {
      m.t.push_back({ring(j, i), ring(j, i + 1), ring(j + 1, i + 1)});
      m.t.push_back({ring(j, i), ring(j + 1, i + 1), ring(j + 1, i)});
    }
  for (int i = 0; i < nt; ++i) m.t.push_back({top, ring(np - 1, i), ring(np - 1, i + 1)});
  compute_normals(m);
  return m;
}

void compute_normals(SurfaceMesh& m) {
  m.n.assign(m.p.size(), Eigen::Vector3d::Zero());
  double volume = 0;
  for (const auto& t : m.t) {
    const Eigen::Vector3d& a = m.p[t[0]];
    const Eigen::Vector3d& b = m.p[t[1]];
    const Eigen::Vector3d& c = m.p[t[2]];
    const Eigen::Vector3d fn = (b - a).cross(c - a);
    volume += a.dot(b.cross(c));
    for (int k : t) m.n[k] += fn;
  }
  for (auto& n : m.n) n = (volume < 0 ? -1.0 : 1.0) * n.normalized();
}

SurfaceMesh transformed(SurfaceMesh m, const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
  for (auto& p : m.p) p = r * p + t;
  compute_normals(m);
  return m;
}

OracleDrawing visible_contours(const std::vector<SurfaceMesh>& meshes) {
  for (const auto& m : meshes)
    if (m.n.size() != m.p.size()) throw std::invalid_argument("visible_contours: a mesh without a normal per vertex");
  const double W = 1024, H = 768, s = W / 6.0;
  auto to_canvas = [&](const Eigen::Vector3d& p) { return Eigen::Vector2d(W / 2 + p.x() * s, H / 2 - p.y() * s); };
  // All triangles, for the ray casts, bucketed on a grid over the xy bounds.
  struct Tri {
    Eigen::Vector3d a, b, c;
  };
  std::vector<Tri> tris;
  for (const auto& m : meshes)
    for (const auto& t : m.t) tris.push_back({m.p[t[0]], m.p[t[1]], m.p[t[2]]});
  const double cell = 0.05;
  std::map<std::pair<int, int>, std::vector<int>> grid;
  for (int k = 0; k < static_cast<int>(tris.size()); ++k) {
    const auto& T = tris[k];
    const double x0 = std::min({T.a.x(), T.b.x(), T.c.x()}), x1 = std::max({T.a.x(), T.b.x(), T.c.x()});
    const double y0 = std::min({T.a.y(), T.b.y(), T.c.y()}), y1 = std::max({T.a.y(), T.b.y(), T.c.y()});
    for (int i = static_cast<int>(std::floor(x0 / cell)); i <= static_cast<int>(std::floor(x1 / cell)); ++i)
      for (int j = static_cast<int>(std::floor(y0 / cell)); j <= static_cast<int>(std::floor(y1 / cell)); ++j)
        grid[{i, j}].push_back(k);
  }
  auto occluded = [&](const Eigen::Vector3d& p) {
    const auto it = grid.find({static_cast<int>(std::floor(p.x() / cell)), static_cast<int>(std::floor(p.y() / cell))});
    if (it == grid.end()) return false;
    for (int k : it->second) {
      const auto& T = tris[k];
      // The sheet the contour point lies on folds there: its own neighbourhood is not an occluder.
      if (((T.a + T.b + T.c) / 3 - p).norm() < 0.12) continue;
      const Eigen::Vector2d a = T.a.head<2>(), b = T.b.head<2>(), c = T.c.head<2>(), q = p.head<2>();
      const double d = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
      if (std::abs(d) < 1e-14) continue;
      const double l1 = ((q - a).x() * (c - a).y() - (q - a).y() * (c - a).x()) / d;
      const double l2 = ((b - a).x() * (q - a).y() - (b - a).y() * (q - a).x()) / d;
      if (l1 < 0 || l2 < 0 || l1 + l2 > 1) continue;
      const double z = T.a.z() + l1 * (T.b.z() - T.a.z()) + l2 * (T.c.z() - T.a.z());
      if (z > p.z() + 0.01) return true;
    }
    return false;
  };
  struct Run {
    std::vector<Eigen::Vector3d> p;
    std::vector<Eigen::Vector2d> n2;  // projected outward normal (canvas)
    bool loop = false;
  };
  std::vector<Run> runs, hidden_runs;
  for (const auto& m : meshes) {
    // Contour generator: per triangle, the segment where g = n . z crosses zero; linked by edges.
    auto g = [&](int v) { return m.n[v].z(); };
    std::map<std::pair<int, int>, int> edge_point;  // mesh edge -> crossing index
    std::vector<Eigen::Vector3d> cp, cn;
    auto crossing = [&](int a, int b) {
      const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
      if (auto it = edge_point.find(key); it != edge_point.end()) return it->second;
      const double t = g(a) / (g(a) - g(b));
      cp.push_back(m.p[a] + t * (m.p[b] - m.p[a]));
      cn.push_back((m.n[a] + t * (m.n[b] - m.n[a])).normalized());
      edge_point[key] = static_cast<int>(cp.size()) - 1;
      return static_cast<int>(cp.size()) - 1;
    };
    std::vector<std::vector<int>> adj;
    for (const auto& t : m.t) {
      std::vector<int> ends;
      for (int e = 0; e < 3; ++e) {
        const int a = t[e], b = t[(e + 1) % 3];
        if ((g(a) > 0) != (g(b) > 0)) ends.push_back(crossing(a, b));
      }
      if (ends.size() != 2) continue;
      adj.resize(cp.size());
      adj[ends[0]].push_back(ends[1]);
      adj[ends[1]].push_back(ends[0]);
    }
    adj.resize(cp.size());
    std::vector<char> used(cp.size(), 0);
    for (std::size_t start = 0; start < cp.size(); ++start) {
      if (used[start] || adj[start].size() != 2) continue;
      // Walk the loop, subdividing each segment so visibility changes are found to ~1 px.
      std::vector<int> loop{static_cast<int>(start)};
      used[start] = 1;
      int prev = -1, cur = static_cast<int>(start);
      while (true) {
        int nxt = adj[cur][0] == prev ? adj[cur][1] : adj[cur][0];
        if (nxt == static_cast<int>(start) || used[nxt]) break;
        used[nxt] = 1;
        loop.push_back(nxt);
        prev = cur;
        cur = nxt;
      }
      std::vector<Eigen::Vector3d> pts;
      std::vector<Eigen::Vector2d> nrm;
      std::vector<char> vis;
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const Eigen::Vector3d a = cp[loop[i]], b = cp[loop[(i + 1) % loop.size()]];
        const Eigen::Vector3d na = cn[loop[i]], nb = cn[loop[(i + 1) % loop.size()]];
        const int sub = std::max(1, static_cast<int>(std::ceil((b - a).head<2>().norm() * s)));
        for (int k = 0; k < sub; ++k) {
          const double t = static_cast<double>(k) / sub;
          const Eigen::Vector3d p = a + t * (b - a), nn = na + t * (nb - na);
          pts.push_back(p);
          nrm.push_back(Eigen::Vector2d(nn.x(), -nn.y()).normalized());
          vis.push_back(!occluded(p));
        }
      }
      // A single sample whose neighbours both disagree is ray-casting noise at a grazing angle.
      const std::size_t n = pts.size();
      const std::vector<char> raw = vis;
      for (std::size_t i = 0; i < n; ++i)
        if (raw[(i + n - 1) % n] == raw[(i + 1) % n] && raw[i] != raw[(i + 1) % n]) vis[i] = raw[(i + 1) % n];
      // Visible runs; a loop that is visible throughout stays closed.
      if (std::all_of(vis.begin(), vis.end(), [](char v) { return v; })) {
        runs.push_back({pts, nrm, true});
        continue;
      }
      // Start at an invisible point after a visible one, so that no run wraps around the start.
      std::size_t first = 0;
      while (first < n && !(!vis[first] && vis[(first + n - 1) % n])) ++first;
      if (first == n) first = 0;  // hidden throughout
      Run r, h;
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = (first + k) % n;
        if (vis[i]) {
          r.p.push_back(pts[i]);
          r.n2.push_back(nrm[i]);
          if (!h.p.empty()) hidden_runs.push_back(h);
          h = Run{};
        } else {
          h.p.push_back(pts[i]);
          if (r.p.size() >= 4) runs.push_back(r);
          r = Run{};
        }
      }
      if (r.p.size() >= 4) runs.push_back(r);
      if (!h.p.empty()) hidden_runs.push_back(h);
    }
  }
  OracleDrawing out;
  for (const Run& r : hidden_runs) {
    out.hidden.emplace_back();
    for (const auto& p : r.p) out.hidden.back().push_back(to_canvas(p));
  }
  std::vector<std::vector<Eigen::Vector2d>> strokes;
  for (auto& r : runs) {
    std::vector<Eigen::Vector2d> q;
    for (const auto& p : r.p) q.push_back(to_canvas(p));
    // Surface on the left (as seen): the tangent d with user_left(d) = -n, i.e. d = (n.y, -n.x).
    double agree = 0;
    for (std::size_t i = 1; i < q.size(); ++i)
      agree += (q[i] - q[i - 1]).dot(Eigen::Vector2d(r.n2[i].y(), -r.n2[i].x()));
    if (agree < 0) std::reverse(q.begin(), q.end());
    if (r.loop) q.push_back(q.front());
    strokes.push_back(q);
    Stroke st;
    for (const auto& p : q) st.points.push_back({p.x(), p.y()});
    out.sketch.strokes.push_back(st);
  }
  // Run ends: a T where another visible contour passes within 3 px, else a cusp. Points of a run
  // count when they are of another run or far along the arc from this end (the bean's tee ends on
  // its own run); strokes are sampled about 1 px apart.
  auto nearest_other = [&](std::size_t a, bool at_front, const Eigen::Vector2d& end) {
    std::pair<double, Eigen::Vector2d> best{1e18, Eigen::Vector2d::Zero()};  // distance, tangent there
    for (std::size_t b = 0; b < strokes.size(); ++b) {
      const auto& q = strokes[b];
      for (std::size_t i = 0; i + 1 < q.size(); ++i) {
        if (b == a && (at_front ? i : q.size() - 1 - i) <= 40) continue;
        const double d = (q[i] - end).norm();
        if (d < best.first) best = {d, (q[i + 1] - q[i]).normalized()};
      }
    }
    return best;
  };
  std::vector<Eigen::Vector2d> ends;
  for (std::size_t a = 0; a < runs.size(); ++a) {
    if (runs[a].loop) continue;
    const auto& q = strokes[a];
    for (const bool at_front : {true, false}) {
      const Eigen::Vector2d end = at_front ? q.front() : q.back();
      const Eigen::Vector2d inner = q[at_front ? std::min<std::size_t>(10, q.size() - 1)
                                               : q.size() - 1 - std::min<std::size_t>(10, q.size() - 1)];
      const auto [distance, tangent] = nearest_other(a, at_front, end);
      const bool tee = distance <= 3;
      (tee ? out.tees : out.cusps)++;
      for (const Eigen::Vector2d& e : ends)
        if ((e - end).norm() < 20 && out.degenerate.empty()) out.degenerate = "two junctions within 20 px";
      ends.push_back(end);
      if (!tee && distance < 15 && out.degenerate.empty()) out.degenerate = "a cusp within 15 px of another contour";
      const Eigen::Vector2d stem = (end - inner).normalized();
      if (tee && std::abs(stem.x() * tangent.y() - stem.y() * tangent.x()) < std::sin(20 * M_PI / 180) &&
          out.degenerate.empty())
        out.degenerate = "a T-junction within 20 degrees of tangent";
    }
  }
  for (const auto& h : out.hidden) {
    double length = 0;
    for (std::size_t i = 1; i < h.size(); ++i) length += (h[i] - h[i - 1]).norm();
    if (length < 10 && out.degenerate.empty()) out.degenerate = "a hidden gap under 10 px";
  }
  return out;
}

Eigen::Matrix3d rotation_x(double deg) {
  return Eigen::AngleAxisd(deg * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

Eigen::Matrix3d rotation_y(double deg) {
  return Eigen::AngleAxisd(deg * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

Eigen::Matrix3d rotation_z(double deg) {
  return Eigen::AngleAxisd(deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

SurfaceMesh ellipsoid(double a, double b, double c, int nt, int np) {
  return sphere_like(
      [=](double t, double f) {
        return Eigen::Vector3d(a * std::cos(f) * std::cos(t), b * std::cos(f) * std::sin(t), c * std::sin(f));
      },
      nt, np);
}

SurfaceMesh torus(double R, double r, int nu, int nv) {
  return torus_like(
      [=](double u, double v) {
        return Eigen::Vector3d((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                               r * std::sin(v));
      },
      nu, nv);
}

SurfaceMesh bean(double length, double radius, double bend_radius, int nt, int np) {
  return sphere_like(
      [=](double t, double f) {
        // Long axis along y; bend in the y-x plane around the point (bend_radius, 0).
        const Eigen::Vector3d e(radius * std::cos(f) * std::cos(t), length * std::sin(f),
                                radius * std::cos(f) * std::sin(t));
        const double beta = e.y() / bend_radius;
        return Eigen::Vector3d(bend_radius - (bend_radius - e.x()) * std::cos(beta),
                               (bend_radius - e.x()) * std::sin(beta), e.z());
      },
      nt, np);
}

}  // namespace inkshape::core::test_oracle
