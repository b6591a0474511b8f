#include "inkshape/core/implicit/polygonizer.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "parallel_runs.h"

namespace inkshape::core {

namespace {

using Key = std::uint64_t;
constexpr int kBits = 21;
constexpr std::int64_t kOffset = std::int64_t{1} << (kBits - 1);

Key pack(std::int64_t i, std::int64_t j, std::int64_t k) {
  const auto u = [](std::int64_t v) { return static_cast<Key>(v + kOffset) & ((Key{1} << kBits) - 1); };
  return (u(i) << (2 * kBits)) | (u(j) << kBits) | u(k);
}

struct EdgeKeyHash {
  std::size_t operator()(const std::pair<Key, Key>& e) const {
    return std::hash<Key>()(e.first * 0x9E3779B97F4A7C15ULL ^ e.second);
  }
};

/// A corner exactly on the surface would make the piecewise-linear level set singular: nudge it
/// outside (docs/implicit_surfaces.md §3, step 3). NaN (far outside the data) counts as outside too.
double nudged(double v) { return (v == 0.0 || std::isnan(v)) ? 1e-12 : v; }

// The six tetrahedra of the Kuhn triangulation of the unit cube: 0 -> e_a -> e_a + e_b -> (1,1,1)
// for each permutation (a, b, c) of the axes. Corner index = x + 2y + 4z.
constexpr std::array<std::array<int, 4>, 6> kTets = {{
    {0, 1, 3, 7},  // x, y, z
    {0, 1, 5, 7},  // x, z, y
    {0, 2, 3, 7},  // y, x, z
    {0, 2, 6, 7},  // y, z, x
    {0, 4, 5, 7},  // z, x, y
    {0, 4, 6, 7},  // z, y, x
}};

class Polygonizer {
 public:
  // The tables start small and grow: a coarse lattice (the remesher's start) has a few thousand
  // corners, and clearing and freeing room for 65536 cost more than its whole surface.
  Polygonizer(const ScalarField& f, const PolygonizeOptions& o) : f_(f), o_(o) {
    values_.reserve(1 << 12);
    edges_.reserve(1 << 12);
  }

  Polygonization run(std::span<const Eigen::Vector3d> seeds) {
    if (!seeds.empty()) origin_ = seeds[0] - Eigen::Vector3d(0.31, 0.17, 0.23) * o_.cell_size;
    for (const Eigen::Vector3d& s : seeds) seed(s);
    while (!queue_.empty()) {
      const std::array<std::int64_t, 3> c = queue_.front();
      queue_.pop_front();
      polygonize_cube(c);
    }
    refine_vertices();
    out_.cells_visited = visited_.size();
    return std::move(out_);
  }

 private:
  Eigen::Vector3d corner_position(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return origin_ +
           o_.cell_size * Eigen::Vector3d(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k));
  }

  double eval(const Eigen::Vector3d& p) {
    ++out_.field_evaluations;
    return nudged(f_.value(p));
  }

  double corner(std::int64_t i, std::int64_t j, std::int64_t k) {
    const Key key = pack(i, j, k);
    auto it = values_.find(key);
    if (it != values_.end()) return it->second;
    const double v = eval(corner_position(i, j, k));
    values_.emplace(key, v);
    return v;
  }

  bool inside_bounds(const std::array<std::int64_t, 3>& c) const {
    const Eigen::Vector3d lo = corner_position(c[0], c[1], c[2]);
    const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(o_.cell_size);
    return (hi.array() >= o_.bounds_min.array()).all() && (lo.array() <= o_.bounds_max.array()).all();
  }

  void push(const std::array<std::int64_t, 3>& c) {
    if (!inside_bounds(c) || visited_.size() >= o_.max_cells) {
      out_.reached_bounds = true;
      return;
    }
    if (visited_.insert(pack(c[0], c[1], c[2])).second) queue_.push_back(c);
  }

  bool straddles(const std::array<std::int64_t, 3>& c) {
    bool neg = false, pos = false;
    for (int n = 0; n < 8; ++n) {
      const double v = corner(c[0] + (n & 1), c[1] + ((n >> 1) & 1), c[2] + ((n >> 2) & 1));
      (v < 0 ? neg : pos) = true;
    }
    return neg && pos;
  }

  void seed(const Eigen::Vector3d& s) {
    const Eigen::Vector3d g = (s - origin_) / o_.cell_size;
    const std::array<std::int64_t, 3> c = {static_cast<std::int64_t>(std::floor(g.x())),
                                           static_cast<std::int64_t>(std::floor(g.y())),
                                           static_cast<std::int64_t>(std::floor(g.z()))};
    if (visited_.count(pack(c[0], c[1], c[2]))) return;
    // A seed on the surface lies in a cube the surface crosses, unless the surface only grazes
    // it: then one of its neighbours has the sign change.
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const std::array<std::int64_t, 3> n = {c[0] + dx, c[1] + dy, c[2] + dz};
          if ((dx || dy || dz) && visited_.count(pack(n[0], n[1], n[2]))) return;  // already traced
        }
    if (straddles(c)) {
      push(c);
      return;
    }
    bool found = false;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const std::array<std::int64_t, 3> n = {c[0] + dx, c[1] + dy, c[2] + dz};
          if (straddles(n)) {
            push(n);
            found = true;
          }
        }
    if (!found) ++out_.missed_seeds;
  }

  // The vertex on the lattice segment between two corners (shared by every cube and tetrahedron
  // that has this segment).
  std::uint32_t edge_vertex(Key ka, const Eigen::Vector3d& pa, double va, Key kb, const Eigen::Vector3d& pb,
                            double vb) {
    if (kb < ka) {
      std::swap(ka, kb);
      std::swap(va, vb);
      return edge_vertex_ordered(ka, pb, va, kb, pa, vb);
    }
    return edge_vertex_ordered(ka, pa, va, kb, pb, vb);
  }

  std::uint32_t edge_vertex_ordered(Key ka, const Eigen::Vector3d& pa, double va, Key kb, const Eigen::Vector3d& pb,
                                    double vb) {
    const auto key = std::make_pair(ka, kb);
    auto it = edges_.find(key);
    if (it != edges_.end()) return it->second;
    // Placed on the surface by refine_vertices once the walk is done: the walk needs only the
    // corners' signs, and the vertices' roots are independent of each other.
    const auto index = static_cast<std::uint32_t>(out_.mesh.positions.size());
    out_.mesh.positions.push_back(pa);
    out_.mesh.normals.push_back(Eigen::Vector3d::UnitZ());
    edges_on_.push_back({pa, pb, va, vb});
    edges_.emplace(key, index);
    return index;
  }

  /// Each vertex's root on its lattice edge, and its normal, split over threads in contiguous
  /// runs: every vertex is computed alone, so the mesh is the same whatever the thread count.
  void refine_vertices() {
    const std::size_t n = edges_on_.size();
    const unsigned threads = n < 4096 ? 1u : static_cast<unsigned>(std::max(0, o_.threads));
    std::vector<std::size_t> evaluations(kMaxRunThreads, 0);
    parallel_runs(n, threads, [&](unsigned t, std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) evaluations[t] += refine_vertex(i);
    });
    for (std::size_t e : evaluations) out_.field_evaluations += e;
  }

  /// Illinois regula falsi on the vertex's edge [pa, pb], the root bracketed by the signs of va and
  /// vb; it stops when the distance to the root, estimated from the local slope, is below the
  /// tolerance. The normal is the gradient's direction there. Returns the field evaluations made.
  std::size_t refine_vertex(std::size_t index) {
    const auto& [pa, pb, va, vb] = edges_on_[index];
    const double len = (pb - pa).norm();
    const double tol = o_.tolerance * o_.cell_size;
    double ta = 0.0, tb = 1.0, fa = va, fb = vb;
    double t = fa / (fa - fb);
    int side = 0;
    std::size_t evaluations = 1;
    for (int step = 0; step < o_.refine_steps; ++step, ++evaluations) {
      t = (ta * fb - tb * fa) / (fb - fa);
      const double ft = nudged(f_.value(pa + t * (pb - pa)));
      const double slope = std::abs(fb - fa) / ((tb - ta) * len);
      if (std::abs(ft) <= tol * slope) {
        ++evaluations;
        break;
      }
      if ((ft < 0) == (fa < 0)) {
        ta = t;
        fa = ft;
        if (side == -1) fb *= 0.5;
        side = -1;
      } else {
        tb = t;
        fb = ft;
        if (side == 1) fa *= 0.5;
        side = 1;
      }
    }
    const Eigen::Vector3d p = pa + t * (pb - pa);
    Eigen::Vector3d g;
    f_.value_and_gradient(p, g);
    const double gn = g.norm();
    out_.mesh.positions[index] = p;
    out_.mesh.normals[index] =
        gn > 0 ? Eigen::Vector3d(g / gn) : Eigen::Vector3d((pb - pa).normalized() * (vb > va ? 1 : -1));
    return evaluations;
  }

  void polygonize_cube(const std::array<std::int64_t, 3>& c) {
    std::array<double, 8> v;
    std::array<Key, 8> k;
    std::array<Eigen::Vector3d, 8> p;
    for (int n = 0; n < 8; ++n) {
      const std::int64_t i = c[0] + (n & 1), j = c[1] + ((n >> 1) & 1), l = c[2] + ((n >> 2) & 1);
      v[n] = corner(i, j, l);
      k[n] = pack(i, j, l);
      p[n] = corner_position(i, j, l);
    }
    for (const auto& tet : kTets) polygonize_tet(tet, v, k, p);

    // Continue into each neighbour across a face the surface crosses.
    static constexpr std::array<std::array<int, 4>, 6> kFaces = {
        {{0, 2, 4, 6}, {1, 3, 5, 7}, {0, 1, 4, 5}, {2, 3, 6, 7}, {0, 1, 2, 3}, {4, 5, 6, 7}}};
    static constexpr std::array<std::array<int, 3>, 6> kStep = {
        {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}}};
    for (int face = 0; face < 6; ++face) {
      bool neg = false, pos = false;
      for (int n : kFaces[face]) (v[n] < 0 ? neg : pos) = true;
      if (neg && pos) push({c[0] + kStep[face][0], c[1] + kStep[face][1], c[2] + kStep[face][2]});
    }
  }

  void polygonize_tet(const std::array<int, 4>& tet, const std::array<double, 8>& v, const std::array<Key, 8>& k,
                      const std::array<Eigen::Vector3d, 8>& p) {
    std::array<int, 4> neg{}, pos{};
    int nn = 0, np = 0;
    for (int corner_index : tet) (v[corner_index] < 0 ? neg[nn++] : pos[np++]) = corner_index;
    if (nn == 0 || np == 0) return;

    // Where the linear interpolant crosses zero on a segment, and the vertex there.
    auto linear_point = [&](int a, int b) { return p[a] + (v[a] / (v[a] - v[b])) * (p[b] - p[a]); };
    auto vertex = [&](int a, int b) { return edge_vertex(k[a], p[a], v[a], k[b], p[b], v[b]); };
    // Orient each triangle by the piecewise-linear level set: its normal must point from the
    // negative corners to the positive ones. (The refined positions are not used for this: they
    // can make slivers flip.)
    Eigen::Vector3d toward_positive = Eigen::Vector3d::Zero();
    for (int i = 0; i < np; ++i) toward_positive += p[pos[i]] / np;
    for (int i = 0; i < nn; ++i) toward_positive -= p[neg[i]] / nn;
    auto emit = [&](std::array<std::pair<int, int>, 3> tri) {
      const Eigen::Vector3d a = linear_point(tri[0].first, tri[0].second);
      const Eigen::Vector3d b = linear_point(tri[1].first, tri[1].second);
      const Eigen::Vector3d c = linear_point(tri[2].first, tri[2].second);
      if ((b - a).cross(c - a).dot(toward_positive) < 0) std::swap(tri[1], tri[2]);
      out_.mesh.triangles.push_back({vertex(tri[0].first, tri[0].second), vertex(tri[1].first, tri[1].second),
                                     vertex(tri[2].first, tri[2].second)});
    };
    if (nn == 1 || np == 1) {
      const int lone = nn == 1 ? neg[0] : pos[0];
      const std::array<int, 4>& others = nn == 1 ? pos : neg;
      emit({std::pair{lone, others[0]}, std::pair{lone, others[1]}, std::pair{lone, others[2]}});
    } else {
      // A quad n0p0, n0p1, n1p1, n1p0 (consecutive ones share a corner), split along one diagonal.
      const std::pair<int, int> q0{neg[0], pos[0]}, q1{neg[0], pos[1]}, q2{neg[1], pos[1]}, q3{neg[1], pos[0]};
      emit({q0, q1, q2});
      emit({q0, q2, q3});
    }
  }

  const ScalarField& f_;
  const PolygonizeOptions& o_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  std::unordered_map<Key, double> values_;
  std::unordered_map<std::pair<Key, Key>, std::uint32_t, EdgeKeyHash> edges_;
  std::unordered_set<Key> visited_;
  struct EdgeOfVertex {
    Eigen::Vector3d pa, pb;
    double va, vb;
  };
  std::vector<EdgeOfVertex> edges_on_;  // per vertex, the lattice edge its root lies on
  std::deque<std::array<std::int64_t, 3>> queue_;
  Polygonization out_;
};

}  // namespace

Polygonization polygonize(const ScalarField& field, std::span<const Eigen::Vector3d> seeds,
                          const PolygonizeOptions& options) {
  return Polygonizer(field, options).run(seeds);
}

}  // namespace inkshape::core
